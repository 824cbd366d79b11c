// Adaptive quality while the camera moves, for every viewer (the desktop
// window, the page): motion frames at the view's size divided by one of
// kMotionDivisors, chosen to keep them near the viewer's budget, without
// SSAO and with fewer spheres (far atoms as nucleotides, far nucleotides
// from the coarse table; past the smallest size, still over the budget,
// more of them: kMotionLodScales); then one full-quality frame: kSettleSeconds after
// the last input (a wheel notch, a key or a move may be followed by more),
// or at once when it let go of a drag. Where even the finest motion frame
// is well under the budget (a GPU), the motion frames are full quality too
// (kFullQualityStep). GL-free: the viewers draw what it says.
#pragma once

#include "core/frame/frame.hpp"
#include "core/scale/params.hpp"

#include <iterator>

namespace st::app {

inline constexpr double kSettleSeconds = 0.15;
inline constexpr double kMotionDivisors[] = {1, 1.5, 2, 3, 4, 6};
inline constexpr int kMotionStartStep = 2;             // index into kMotionDivisors of the first motion frame
inline constexpr double kMotionAtomLodPx = 3;          // nucleosomes whose atoms are under 3 px drawn as nucleotides
inline constexpr double kMotionNucleotideLodPx = 2;    // and those whose nucleotides are under 2 px with a third of them
// The steps after the last divisor: both LOD sizes above times these (the
// atoms level's motion frames are bound by their spheres' vertices, not
// their pixels, at the smallest size).
inline constexpr double kMotionLodScales[] = {1, 2, 4, 8};
inline constexpr double kMotionCoarserAbove = 1.2;     // of the budget: the next motion frame coarser
inline constexpr double kMotionFinerBelow = 0.45;      // of the budget: the next motion frame finer
// The step before the first divisor: motion frames at full quality (SSAO,
// every sphere). Left when one goes over the budget, and tried again only
// after kFullQualityRetryFrames finer ones in a row under it, so that the
// SSAO does not blink on and off from frame to frame.
inline constexpr int kFullQualityStep = -1;
inline constexpr int kFullQualityRetryFrames = 60;

// Whether the next frame is still a motion frame for want of time since the
// last input (since_input_s seconds ago); ended_motion: that input let go
// of a drag, after which no motion follows, so the full frame need not wait.
// (A new highlight under the cursor is no input: the viewers shade the last
// frame again with it, Renderer::recomposite.)
inline bool settling(double since_input_s, bool ended_motion) { return !ended_motion && since_input_s < kSettleSeconds; }

class MotionQuality {
public:
    explicit MotionQuality(double budget_ms) : budget_ms_(budget_ms) {}
    // The size of the next frame for a view of w x h pixels.
    frame::Viewport size(int w, int h, bool full) const;
    // The parameters of the next frame: a motion frame's have fewer spheres.
    scale::ScaleParams params(const scale::ScaleParams& p, bool full) const;
    // Without SSAO (motion frames below full quality, or SSAO turned off).
    static void drop_ssao(frame::Frame& f);
    // Whether the next motion frame is drawn as a full frame would be.
    bool full_quality() const { return step_ == kFullQualityStep; }
    // Whether the next frame (full or not) is drawn without SSAO.
    bool drops_ssao(bool full) const { return !full && !full_quality(); }
    // Whether the next frame is a full frame: asked for, or a motion frame at
    // full quality, after which none is due when the camera comes to rest.
    bool draws_full(bool full) const { return full || full_quality(); }
    // After a motion frame that cost ms: coarser over the budget, finer well
    // under it: over the divisors, then over the LOD scales.
    void adapt(double ms);
    static constexpr int kLastStep = static_cast<int>(std::size(kMotionDivisors) + std::size(kMotionLodScales)) - 2;
    int step() const { return step_; }
    double budget_ms() const { return budget_ms_; }

private:
    double budget_ms_;
    int step_ = kMotionStartStep;
    int retry_in_ = 0;  // frames under the budget at step 0 before full quality is tried again
};

}  // namespace st::app
