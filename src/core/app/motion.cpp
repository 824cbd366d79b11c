#include "core/app/motion.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace st::app {

namespace {

constexpr int kLastDivisor = static_cast<int>(std::size(kMotionDivisors)) - 1;

}  // namespace

frame::Viewport MotionQuality::size(int w, int h, bool full) const {
    constexpr int kMinSidePx = 16;
    const double div = full || full_quality() ? 1.0 : kMotionDivisors[std::min(step_, kLastDivisor)];
    return {std::max(kMinSidePx, static_cast<int>(std::lround(w / div))), std::max(kMinSidePx, static_cast<int>(std::lround(h / div)))};
}

scale::ScaleParams MotionQuality::params(const scale::ScaleParams& p, bool full) const {
    scale::ScaleParams q = p;
    if (!full && !full_quality()) {
        const double k = kMotionLodScales[std::max(0, step_ - kLastDivisor)];
        q.atom_lod_px = std::max(q.atom_lod_px, kMotionAtomLodPx * k);
        q.nucleotide_lod_px = std::max(q.nucleotide_lod_px, kMotionNucleotideLodPx * k);
    }
    return q;
}

void MotionQuality::drop_ssao(frame::Frame& f) {
    for (auto& l : f.layers) l.ao.enabled = false;
}

void MotionQuality::adapt(double ms) {
    if (ms > budget_ms_ * kMotionCoarserAbove && step_ < kLastStep) {
        if (full_quality()) retry_in_ = kFullQualityRetryFrames;
        ++step_;
    } else if (ms < budget_ms_ * kMotionFinerBelow) {
        if (step_ > 0) --step_;
        else if (step_ == 0 && retry_in_ > 0) --retry_in_;
        else if (step_ == 0) step_ = kFullQualityStep;
    }
}

}  // namespace st::app
