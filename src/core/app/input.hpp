// Input events to actions: the mapping of the viewer's mouse and keys
// (README, "The viewer"), GL-free so that a test or a script drives it the
// way a hand does. Navigation goes to the Navigator at once; what needs
// the picture (a click, the hover) or the application (a screenshot, a
// keyframe, help, quit) comes back as an AppAction.
#pragma once

#include <optional>
#include <string>

#include "core/app/navigator.hpp"

namespace st::app {

enum class Button { Left, Right, Middle };
enum class Key { Plus, Minus, PageUp, PageDown, Home, Digit, Screenshot, Keyframe, Help, Escape, Other };

struct KeyEvent {
    Key key = Key::Other;
    int digit = 0;  // Key::Digit: 0..9
    bool shift = false;
};

struct AppAction {
    enum class Kind { Click, Screenshot, Keyframe, Help, Quit };
    Kind kind;
    double x = 0, y = 0;  // Click: window pixels, top row 0
};

struct InputTuning {
    double click_slop_px = 4;      // a press and release closer than this is a click, not a drag
    double key_zoom_notches = 1;   // + and -: one wheel notch
    double page_zoom_notches = 5;  // PgUp and PgDn
};

class InputMapper {
public:
    explicit InputMapper(Navigator& nav, InputTuning t = {}) : nav_(nav), tuning_(t) {}

    // The cursor moved to (x, y) (window pixels, top row 0) in a viewport
    // `height_px` tall; drags orbit (left) or pan (right, middle).
    void move(double x, double y, int height_px);
    std::optional<AppAction> press(Button b, double x, double y);
    // Releases a button; a press and release without a drag is a click.
    std::optional<AppAction> release(Button b, double x, double y, const Genome& g, const scale::ScaleParams& p);
    // Scroll by `dy` notches (positive: away from the user, zooming in).
    void wheel(double dy, bool shift);
    std::optional<AppAction> key(const KeyEvent& k);

    bool dragging() const { return down_.has_value() && dragged_; }
    // Whether releasing b now ends a pan, after which the focus follows the
    // view (Navigator::end_pan): the viewer has a new frame to draw.
    bool ends_pan(Button b) const { return dragging() && down_->button == b && b != Button::Left; }
    double cursor_x() const { return x_; }
    double cursor_y() const { return y_; }

private:
    struct Press {
        Button button;
        double x, y;
    };
    Navigator& nav_;
    InputTuning tuning_;
    std::optional<Press> down_;
    bool dragged_ = false;
    double x_ = 0, y_ = 0;
};

// The names a script or a help text uses for keys: "+", "-", "pageup",
// "pagedown", "home", "0".."9", "p", "k", "f1", "escape"; nullopt if unknown.
std::optional<KeyEvent> key_from_name(const std::string& name);

// The controls, as the help window (F1) and the README list them.
const char* controls_help();

}  // namespace st::app
