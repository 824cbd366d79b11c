// What lies under the cursor, for every viewer (the desktop window, the
// page): the description the tooltip shows and the target the highlight
// follows (Navigator::hover_plan), picked again only when the cursor or
// the picture has moved. GL-free: the viewer passes its pick.
#pragma once

#include <functional>
#include <optional>

#include "core/app/describe.hpp"
#include "core/app/genes.hpp"
#include "core/app/navigator.hpp"

namespace st::app {

// Whether two targets highlight the same element (or both nothing).
bool same_target(const std::optional<ClickTarget>& a, const std::optional<ClickTarget>& b);

class Hover {
public:
    // The cursor moved, or a new full frame may hold something else under it.
    void moved() { stale_ = true; }
    // The cursor is off the view (outside it, over a panel, dragging):
    // nothing described or highlighted. Whether the highlight changed.
    bool clear();
    // A new genome or focus: nothing described or highlighted until the next pick.
    void reset();
    // Picks again when moved(): `pick` says what lies under the cursor.
    // Whether the highlight's target changed (the viewer shades it in).
    bool update(const Genome& g, const Navigator& nav, const std::function<frame::PickResult()>& pick, const GeneTable* genes,
                bool template_is_1aoi);
    const std::optional<ClickTarget>& target() const { return target_; }
    const Description& description() const { return text_; }

private:
    bool stale_ = false;
    std::optional<ClickTarget> target_;
    Description text_;
};

}  // namespace st::app
