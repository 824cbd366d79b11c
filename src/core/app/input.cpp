#include "core/app/input.hpp"

#include <cctype>
#include <cmath>

namespace st::app {

void InputMapper::move(double x, double y, int height_px) {
    const double dx = x - x_, dy = y - y_;
    x_ = x;
    y_ = y;
    if (!down_) return;
    if (!dragged_ && std::hypot(x - down_->x, y - down_->y) < tuning_.click_slop_px) return;
    if (!dragged_) {
        // The drag starts where the button went down.
        dragged_ = true;
        const double ddx = x - down_->x, ddy = y - down_->y;
        if (down_->button == Button::Left) nav_.orbit(ddx, ddy);
        else nav_.pan(ddx, ddy, height_px);
        return;
    }
    if (down_->button == Button::Left) nav_.orbit(dx, dy);
    else nav_.pan(dx, dy, height_px);
}

std::optional<AppAction> InputMapper::press(Button b, double x, double y) {
    x_ = x;
    y_ = y;
    if (!down_) {
        down_ = Press{b, x, y};
        dragged_ = false;
    }
    return std::nullopt;
}

std::optional<AppAction> InputMapper::release(Button b, double x, double y, const Genome& g, const scale::ScaleParams& p) {
    x_ = x;
    y_ = y;
    if (!down_ || down_->button != b) return std::nullopt;
    const bool was_drag = dragged_;
    down_.reset();
    dragged_ = false;
    if (!was_drag) return b == Button::Left ? std::optional<AppAction>(AppAction{AppAction::Kind::Click, x, y}) : std::nullopt;
    if (b != Button::Left) nav_.end_pan(g, p);
    return std::nullopt;
}

void InputMapper::wheel(double dy, bool shift) { nav_.zoom(dy, shift); }

std::optional<AppAction> InputMapper::key(const KeyEvent& k) {
    switch (k.key) {
        case Key::Plus: nav_.zoom(tuning_.key_zoom_notches, k.shift); break;
        case Key::Minus: nav_.zoom(-tuning_.key_zoom_notches, k.shift); break;
        case Key::PageUp: nav_.zoom(tuning_.page_zoom_notches, k.shift); break;
        case Key::PageDown: nav_.zoom(-tuning_.page_zoom_notches, k.shift); break;
        case Key::Home: nav_.home(); break;
        case Key::Digit:
            if (k.digit >= 0 && k.digit < scale::kSemanticCount) nav_.go_to_scale(k.digit);
            break;
        case Key::Screenshot: return AppAction{AppAction::Kind::Screenshot};
        case Key::Keyframe: return AppAction{AppAction::Kind::Keyframe};
        case Key::Help: return AppAction{AppAction::Kind::Help};
        case Key::Escape: return AppAction{AppAction::Kind::Quit};
        case Key::Other: break;
    }
    return std::nullopt;
}

std::optional<KeyEvent> key_from_name(const std::string& name) {
    std::string n;
    for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    KeyEvent k;
    if (n == "+" || n == "plus") k.key = Key::Plus;
    else if (n == "-" || n == "minus") k.key = Key::Minus;
    else if (n == "pageup" || n == "pgup") k.key = Key::PageUp;
    else if (n == "pagedown" || n == "pgdn") k.key = Key::PageDown;
    else if (n == "home") k.key = Key::Home;
    else if (n == "p") k.key = Key::Screenshot;
    else if (n == "k") k.key = Key::Keyframe;
    else if (n == "f1") k.key = Key::Help;
    else if (n == "escape" || n == "esc") k.key = Key::Escape;
    else if (n.size() == 1 && n[0] >= '0' && n[0] <= '9') {
        k.key = Key::Digit;
        k.digit = n[0] - '0';
    } else {
        return std::nullopt;
    }
    return k;
}

const char* controls_help() {
    return "Mouse wheel, +/-, PgUp/PgDn   zoom toward the focus (hold Shift: finer)\n"
           "Left drag                     orbit around the focus\n"
           "Right or middle drag          pan; the focus moves to what is at the centre\n"
           "Click                         make what is under the cursor the focus (drawn lighter on hover)\n"
           "Home                          back to the whole nucleus\n"
           "0-7                           fly to that level (nucleus ... atoms)\n"
           "P                             screenshot (PNG)\n"
           "K                             add a camera keyframe (File > Save keyframes)\n"
           "F1                            this help\n"
           "Esc                           quit\n";
}

}  // namespace st::app
