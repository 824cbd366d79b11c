// Adaptive quality while the camera moves, for every viewer (the desktop
// window, the page): motion frames at the view's size divided by one of
// kMotionDivisors, chosen to keep them near the viewer's budget, without
// SSAO and with fewer spheres (far atoms as nucleotides, far nucleotides
// from the coarse table); then one full-quality frame: kSettleSeconds after
// the last input (a wheel notch, a key or a move may be followed by more),
// or at once when it let go of a drag and full frames are quick. GL-free:
// the viewers draw what it says.
#pragma once

#include "core/frame/frame.hpp"
#include "core/scale/params.hpp"

namespace st::app {

inline constexpr double kSettleSeconds = 0.15;
inline constexpr double kMotionDivisors[] = {1, 1.5, 2, 3, 4, 6};
inline constexpr int kMotionStartStep = 2;             // index into kMotionDivisors of the first motion frame
inline constexpr double kMotionAtomLodPx = 3;          // nucleosomes whose atoms are under 3 px drawn as nucleotides
inline constexpr double kMotionNucleotideLodPx = 2;    // and those whose nucleotides are under 2 px with a third of them
inline constexpr double kMotionCoarserAbove = 1.2;     // of the budget: the next motion frame coarser
inline constexpr double kMotionFinerBelow = 0.45;      // of the budget: the next motion frame finer

// A full frame that took at most this is quick: right after a drag is let
// go the next one is drawn at once (no settle wait: no motion follows), and
// a new highlight of what is under the cursor, picked in it, is drawn at
// full quality again. Where full frames are slower, the settle wait stays,
// so that the highlight is picked in a quick motion frame and the one slow
// full frame already shows it.
inline constexpr double kQuickFullFrameMs = 250;

// Whether the next frame is still a motion frame for want of time since the
// last input (since_input_s seconds ago); ended_motion: that input let go
// of a drag; full_frame_ms: what the last full frame took.
inline bool settling(double since_input_s, bool ended_motion, double full_frame_ms) {
    return !(ended_motion && full_frame_ms <= kQuickFullFrameMs) && since_input_s < kSettleSeconds;
}
inline bool highlight_at_full_quality(bool first_pick_after_release, double full_frame_ms) {
    return first_pick_after_release && full_frame_ms <= kQuickFullFrameMs;
}

class MotionQuality {
public:
    explicit MotionQuality(double budget_ms) : budget_ms_(budget_ms) {}
    // The size of the next frame for a view of w x h pixels.
    frame::Viewport size(int w, int h, bool full) const;
    // The parameters of the next frame: a motion frame's have fewer spheres.
    scale::ScaleParams params(const scale::ScaleParams& p, bool full) const;
    // Without SSAO (motion frames, or SSAO turned off).
    static void drop_ssao(frame::Frame& f);
    // After a motion frame that cost ms: coarser over the budget, finer well under it.
    void adapt(double ms);
    int step() const { return step_; }
    double budget_ms() const { return budget_ms_; }

private:
    double budget_ms_;
    int step_ = kMotionStartStep;
};

}  // namespace st::app
