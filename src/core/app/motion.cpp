#include "core/app/motion.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace st::app {

frame::Viewport MotionQuality::size(int w, int h, bool full) const {
    constexpr int kMinSidePx = 16;
    const double div = full ? 1.0 : kMotionDivisors[step_];
    return {std::max(kMinSidePx, static_cast<int>(std::lround(w / div))), std::max(kMinSidePx, static_cast<int>(std::lround(h / div)))};
}

scale::ScaleParams MotionQuality::params(const scale::ScaleParams& p, bool full) const {
    scale::ScaleParams q = p;
    if (!full) {
        q.atom_lod_px = std::max(q.atom_lod_px, kMotionAtomLodPx);
        q.nucleotide_lod_px = std::max(q.nucleotide_lod_px, kMotionNucleotideLodPx);
    }
    return q;
}

void MotionQuality::drop_ssao(frame::Frame& f) {
    for (auto& l : f.layers) l.ao.enabled = false;
}

void MotionQuality::adapt(double ms) {
    const int last = static_cast<int>(std::size(kMotionDivisors)) - 1;
    if (ms > budget_ms_ * kMotionCoarserAbove && step_ < last) ++step_;
    else if (ms < budget_ms_ * kMotionFinerBelow && step_ > 0) --step_;
}

}  // namespace st::app
