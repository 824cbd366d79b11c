#include "core/app/hover.hpp"

namespace st::app {

bool same_target(const std::optional<ClickTarget>& a, const std::optional<ClickTarget>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || (a->level == b->level && a->element == b->element);
}

bool Hover::clear() {
    text_ = {};
    if (!target_) return false;
    target_.reset();
    return true;
}

void Hover::reset() {
    target_.reset();
    text_ = {};
}

bool Hover::update(const Genome& g, const Navigator& nav, const std::function<frame::PickResult()>& pick, const GeneTable* genes,
                   bool template_is_1aoi) {
    if (!stale_) return false;
    stale_ = false;
    const frame::PickResult hit = pick();
    const auto t = nav.click_target(g, hit);
    text_ = describe(g, hit, genes, template_is_1aoi);
    if (same_target(t, target_)) return false;
    target_ = t;
    return true;
}

}  // namespace st::app
