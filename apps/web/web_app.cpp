#include "web_app.hpp"

#include "render/gl.hpp"
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <nlohmann/json.hpp>

#include "core/app/search.hpp"
#include "core/frame/caption.hpp"
#include "core/frame/colours.hpp"
#include "core/frame/pick.hpp"
#include "core/io/formats.hpp"
#include "../common/hover_view.hpp"
#include "core/molecule/template.hpp"
#include "core/plan/plan.hpp"
#include "core/scale/semantic.hpp"
#include "core/synth/fill.hpp"
#include "core/synth/generator.hpp"

namespace st::web {
namespace {

using json = nlohmann::json;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string hex(frame::Rgb c) {
    auto b = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
    return fmt::format("#{:02x}{:02x}{:02x}", b(c.r), b(c.g), b(c.b));
}

}  // namespace

WebApp::WebApp() : cache_(std::make_unique<frame::FrameCache>()) {
    assets_.nucleosome_template = &molecule::builtin_template();
}

WebApp::~WebApp() = default;

void WebApp::attach_gl() {
    ctx_ = std::make_unique<render::CurrentContext>();
    renderer_.reset();
    if (genome_ && width_ >= 16 && height_ >= 16) renderer_ = std::make_unique<render::Renderer>(*ctx_, frame::Viewport{width_, height_});
    touch();
}

bool generator_options(const std::string& preset, synth::GeneratorOptions& o) {
    if (!synth::apply_preset(preset, o)) return false;
    o.threads = 1;
    return true;
}

std::string WebApp::generate_start(const std::string& preset) {
    synth::GeneratorOptions o;
    if (!generator_options(preset, o)) return fmt::format("unknown preset '{}'", preset);
    try {
        job_started_ = Clock::now();
        job_ = std::make_unique<synth::GenerationJob>(o);
        job_preset_ = preset;
    } catch (const std::exception& e) {
        job_.reset();
        return e.what();
    }
    return "";
}

double WebApp::generate_step(double budget_ms) {
    if (!job_) return -1;
    try {
        const auto t0 = Clock::now();
        bool more = true;
        while (more && ms_since(t0) < budget_ms) more = job_->step();
        if (more || !job_->complete()) return std::min(job_->fraction(), 0.999);
        Genome g = job_->finish();
        job_.reset();
        install(std::move(g), "built-in genome (" + job_preset_ + ")", {fmt::format("generated in {:.0f} ms", ms_since(job_started_))});
        return 1;
    } catch (const std::exception& e) {
        job_.reset();
        error_ = fmt::format("generating the genome: {}", e.what());
        return -1;
    }
}

int WebApp::generate_claim() {
    if (!job_) return -1;
    const size_t t = job_->claim();
    return t < job_->chromosomes() ? static_cast<int>(t) : -1;
}

std::span<Vec3> WebApp::generate_slot(int t) {
    if (!job_ || t < 0) return {};
    return job_->slot(static_cast<size_t>(t));
}

void WebApp::generate_placed(int t) {
    if (job_ && t >= 0) job_->placed(static_cast<size_t>(t));
}

void WebApp::generate_place_here(int t) {
    if (!job_ || t < 0) return;
    const std::vector<Vec3> pos = job_->place(static_cast<size_t>(t));
    std::copy(pos.begin(), pos.end(), job_->slot(static_cast<size_t>(t)).begin());
    job_->placed(static_cast<size_t>(t));
}

bool WebApp::generate_waiting() const { return job_ && !job_->complete(); }

std::string WebApp::open(std::span<const uint8_t> bytes, const std::string& name) {
    try {
        io::ImportReport report;
        Genome g = io::load_genome_from_memory(bytes, name, std::nullopt, {}, report);
        std::vector<std::string> notes;
        if (synth::can_fill(g)) {
            synth::FillOptions f;
            f.threads = 1;
            synth::fill_missing_levels(g, f);
            notes.push_back(synth::generated_note(g));
        }
        install(std::move(g), name, notes);
    } catch (const std::exception& e) {
        error_ = fmt::format("cannot open {}: {}", name, e.what());
        return error_;
    }
    return "";
}

void WebApp::install(Genome g, const std::string& name, const std::vector<std::string>& notes) {
    const bool first = !genome_;
    renderer_.reset();
    cache_ = std::make_unique<frame::FrameCache>();
    genome_ = std::make_unique<Genome>(std::move(g));
    genome_name_ = name;
    notes_ = notes;
    nav_.emplace(*genome_, plan::resolve_focus(*genome_, {}, params_), 0.0);
    input_.emplace(*nav_);
    if (ctx_ && width_ >= 16 && height_ >= 16) renderer_ = std::make_unique<render::Renderer>(*ctx_, frame::Viewport{width_, height_});
    have_frame_ = false;
    hover_.reset();
    if (!first) error_.clear();
    status_ = "loaded " + name;
    touch();
}

void WebApp::resize(int width_px, int height_px, double css_per_px) {
    css_per_px_ = css_per_px > 0 ? css_per_px : 1;
    if (width_px == width_ && height_px == height_) return;
    width_ = width_px;
    height_ = height_px;
    if (ctx_ && genome_ && !renderer_ && width_ >= 16 && height_ >= 16)
        renderer_ = std::make_unique<render::Renderer>(*ctx_, frame::Viewport{width_, height_});
    touch();
}

bool WebApp::moving() const {
    if (!nav_) return false;
    const double since = std::chrono::duration<double>(Clock::now() - last_input_).count();
    return nav_->animating() || (input_ && input_->dragging()) || app::settling(since, released_at_ == last_input_);
}

bool WebApp::tick() {
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last_tick_).count();
    last_tick_ = now;
    if (!genome_ || !renderer_) return false;
    if (nav_->update(dt)) dirty_ = true;
    bool drew = false;
    try {
        const bool mv = moving();
        if (mv && dirty_) {
            render_view(false);
            drew = true;
            adapt_motion(now);
        }
        else if (!mv && (dirty_ || !frame_full_)) render_view(true), drew = true;
        update_hover();
        drew = std::exchange(recomposited_, false) || drew;  // a new highlight shaded into the last frame
    } catch (const std::exception& e) {
        error_ = fmt::format("drawing failed: {}", e.what());
        dirty_ = false;
        frame_full_ = true;
    }
    if (drew) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width_, height_);
        renderer_->present(width_, height_);
    }
    return drew;
}

// The next motion frame's resolution. WebGL draws in the browser's GPU
// process, after the calls return: what a frame costs is the time between
// motion frames (the page's animation frames wait for the GPU), not the
// time of the calls; coarser when over the budget, finer when well under.
void WebApp::adapt_motion(Clock::time_point now) {
    const double interval = std::chrono::duration<double, std::milli>(now - last_motion_).count();
    const bool consecutive = last_motion_ != Clock::time_point{};  // no full-quality frame since the last one
    last_motion_ = now;
    motion_.adapt(consecutive ? std::max(frame_ms_, interval) : frame_ms_);
}

void WebApp::render_view(bool full) {
    // A motion frame at full quality is the full frame of its camera: none
    // is drawn again when the camera comes to rest.
    const bool motion = !full;
    full = motion_.draws_full(full);
    const frame::Viewport size = motion_.size(width_, height_, full);
    const int w = size.width, h = size.height;
    renderer_->resize(size);
    const auto t0 = Clock::now();
    plan::RenderPlan p = nav_->hover_plan(*genome_, params_, hover_.target());
    frame_ = frame::build_frame(*genome_, p, motion_.params(params_, full), assets_, size, *cache_);
    blank_ = p.blank() ? fmt::format("{}: this genome has no data for this level (its finest level is {})", scale::info(p.level).name,
                                     level_name(genome_->finest()))
                       : "";
    build_ms_ = ms_since(t0);
    if (motion_.drops_ssao(full) || ssao_ == 0) app::MotionQuality::drop_ssao(frame_);
    const auto stats = renderer_->draw(frame_);
    glFinish();
    frame_ms_ = ms_since(t0);
    if (full) full_ms_ = frame_ms_;
    if (!motion) last_motion_ = {};
    spheres_ = stats.spheres;
    frame_w_ = w;
    frame_h_ = h;
    ++frames_;
    have_frame_ = true;
    frame_full_ = full;
    dirty_ = false;
    if (full) hover_.moved();  // only full frames: no ping-pong with coarser motion frames
    scale_history_.push_back(p.scale);
}

void WebApp::note_recomposite() {
    ++frames_;
    recomposited_ = true;
}

frame::PickResult WebApp::pick_at(double x, double y) {
    if (!have_frame_ || !renderer_) return {};
    return apps::pick_at(*renderer_, *genome_, frame_, x, y, width_, height_);
}

void WebApp::update_hover() {
    const bool inside = cursor_x_ >= 0 && cursor_y_ >= 0 && cursor_x_ < width_ && cursor_y_ < height_;
    const bool on_view = inside && !(input_ && input_->dragging());
    if (apps::follow_cursor(hover_, on_view, dirty_, *genome_, *nav_, [&] { return pick_at(cursor_x_, cursor_y_); },
                            genes_->fits(genome_->assembly) ? genes_ : nullptr, true))
        rehighlight();
}

void WebApp::rehighlight() {
    if (const auto ms = apps::shade_highlight(renderer_.get(), frame_, dirty_, have_frame_, frame_full_, *genome_, *nav_, params_, hover_)) {
        frame_ms_ = *ms;
        note_recomposite();
    }
}

void WebApp::mouse_move(double x, double y) {
    cursor_x_ = x / css_per_px_;
    cursor_y_ = y / css_per_px_;
    hover_.moved();
    if (!input_) return;
    const bool was = input_->dragging();
    input_->move(cursor_x_, cursor_y_, height_);
    if (input_->dragging() || was) touch();
}

void WebApp::mouse_leave() {
    cursor_x_ = cursor_y_ = -1;
    hover_.moved();
}

void WebApp::mouse_button(int button, bool down, double x, double y) {
    if (!input_) return;
    const app::Button b = button == 0 ? app::Button::Left : button == 2 ? app::Button::Right : app::Button::Middle;
    x /= css_per_px_;
    y /= css_per_px_;
    last_input_ = Clock::now();  // no new frame for the button itself (as the desktop viewer)
    if (down) input_->press(b, x, y);
    else {
        const bool ends_pan = input_->ends_pan(b);
        if (auto a = input_->release(b, x, y, *genome_, params_)) handle(*a);
        released_at_ = last_input_;  // the drag is over: the full frame need not wait
        if (ends_pan) dirty_ = true;
    }
}

void WebApp::wheel(double notches, bool shift) {
    if (!input_) return;
    input_->wheel(notches, shift);
    touch();
}

void WebApp::key(const std::string& name, bool shift) {
    if (!input_) return;
    auto k = app::key_from_name(name);
    if (!k) return;
    k->shift = shift && name != "+";
    if (auto a = input_->key(*k)) handle(*a);
    touch();
}

void WebApp::handle(const app::AppAction& a) {
    if (a.kind != app::AppAction::Kind::Click) return;  // screenshots, help: the page's own buttons
    const auto hit = pick_at(a.x, a.y);
    try {
        if (nav_->click(*genome_, hit, params_)) {
            const auto spec = nav_->focus_spec(*genome_);
            const auto bp = static_cast<uint32_t>(std::max<int64_t>(spec.bp, 0));
            status_ = "focus: " + app::range_label(spec.chromosome, {bp, bp});
        }
    } catch (const std::exception& e) {
        error_ = e.what();
    }
    hover_.reset();
    touch();
}

std::string WebApp::search(const std::string& text) {
    if (!genome_ || !nav_) return "no genome yet";
    try {
        const app::SearchHit hit = app::search(text, *genome_, *genes_);
        nav_->focus_on(*genome_, hit.spec, params_, static_cast<double>(scale::Semantic::Chromosome));
        status_ = "found " + hit.label;
        error_.clear();
        hover_.reset();
        touch();
        return "";
    } catch (const std::exception& e) {
        error_ = e.what();
        return error_;
    }
}

std::string WebApp::complete(const std::string& prefix) const {
    json out = json::array();
    if (prefix.empty()) return out.dump();
    for (const app::Gene* g : genes_->complete(prefix, 12))
        out.push_back({{"symbol", g->symbol}, {"description", g->description}, {"chrom", g->chrom}, {"start", g->start}});
    return out.dump();
}

void WebApp::go_to_scale(double s) {
    if (nav_) nav_->go_to_scale(s), touch();
}
void WebApp::set_scale(double s) {
    if (nav_) nav_->set_scale(s), touch();
}
void WebApp::set_offset(double o) {
    if (nav_) nav_->set_offset(o), touch();
}
void WebApp::home() {
    if (nav_) nav_->home(), touch();
}

std::string WebApp::set_param(const std::string& name, double value) {
    for (const auto& s : scale::param_specs()) {
        if (name != s.name) continue;
        if (!(value >= s.min && value <= s.max)) return fmt::format("{}: {} is outside {}..{}", name, value, s.min, s.max);
        scale::ScaleParams p = params_;
        p.*s.field = value;
        if (auto why = scale::check(p); !why.empty()) return why;
        params_ = p;
        touch();
        return "";
    }
    return "unknown parameter " + name;
}

void WebApp::reset_params() {
    params_ = {};
    touch();
}

std::string WebApp::load_params(const std::string& text) {
    try {
        params_ = scale::params_from_json(text, "preset");
        touch();
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string WebApp::use_preset(const std::string& name) {
    try {
        params_ = scale::builtin_preset(name);
        touch();
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string WebApp::params_file() const { return scale::params_to_json(params_); }

std::string WebApp::params_json() const {
    const scale::ScaleParams defaults;
    json out = json::array();
    for (const auto& s : scale::param_specs())
        out.push_back({{"name", s.name}, {"help", s.help}, {"value", params_.*s.field}, {"default", defaults.*s.field}, {"min", s.min}, {"max", s.max}});
    return out.dump();
}

void WebApp::set_histones(bool on) {
    params_.histones = on ? 1 : 0;
    touch();
}

void WebApp::set_ssao(int quality) {
    ssao_ = std::clamp(quality, 0, 2);
    if (ssao_ == 1) params_.ssao_samples = std::min(params_.ssao_samples, 8.0);
    if (ssao_ == 2) params_.ssao_samples = scale::ScaleParams{}.ssao_samples;
    touch();
}

std::string WebApp::set_view(const std::string& focus, double s, double offset) {
    if (!genome_ || !nav_) return "no genome yet";
    try {
        if (!focus.empty()) {
            const app::SearchHit hit = app::search(focus, *genome_, *genes_);
            nav_->focus_on(*genome_, hit.spec, params_);
        }
        nav_->set_scale(std::clamp(s, 0.0, static_cast<double>(scale::kSemanticCount - 1)));
        nav_->set_offset(offset);
        touch();
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string WebApp::state_json() const {
    json s;
    s["loaded"] = genome_ != nullptr;
    s["error"] = error_;
    s["status"] = status_;
    s["genome"] = genome_name_;
    s["notes"] = notes_;
    if (nav_ && genome_) {
        const double sc = nav_->scale();
        const int level = std::clamp(static_cast<int>(std::floor(sc + 1e-9)), 0, scale::kSemanticCount - 1);
        s["scale"] = sc;
        s["scale_goal"] = nav_->scale_goal();
        s["offset"] = nav_->offset();
        s["level"] = level;
        s["level_name"] = scale::info(static_cast<scale::Semantic>(level)).name;
        const auto spec = nav_->focus_spec(*genome_);
        s["focus"] = {{"chromosome", spec.chromosome}, {"copy", spec.copy_index}, {"bp", spec.bp}};
        const auto& chrom = genome_->chromosomes[nav_->focus().chromosome];
        s["focus"]["label"] = app::copy_label(*genome_, nav_->focus().chromosome);
        s["focus"]["length"] = chrom.length;
        s["focus"]["band"] = app::Cytobands::builtin().band_at(chrom.name, static_cast<uint32_t>(std::max<int64_t>(spec.bp, 0)));
        s["moving"] = moving();
    }
    s["hover"] = {{"title", hover_.description().title}, {"lines", hover_.description().lines}};
    s["frame"] = {{"ms", frame_ms_}, {"build_ms", build_ms_}, {"full_ms", full_ms_}, {"full", frame_full_}, {"width", frame_w_},
                  {"height", frame_h_}, {"spheres", spheres_}, {"count", frames_}};
    s["blank"] = blank_;
    return s.dump();
}

std::string WebApp::static_json() const {
    json s;
    json levels = json::array();
    for (const auto& i : scale::semantic_table()) levels.push_back(std::string(i.name));
    s["levels"] = levels;
    json chroms = json::array();
    if (genome_) {
        for (uint32_t c = 0; c < genome_->chromosomes.size(); ++c) {
            const auto& ch = genome_->chromosomes[c];
            chroms.push_back({{"index", c}, {"name", ch.name}, {"copy", ch.copy_index}, {"label", app::copy_label(*genome_, c)},
                              {"length", ch.length}, {"colour", hex(frame::chromosome_colour(ch.name, ch.copy_index))}});
        }
    }
    s["chromosomes"] = chroms;
    s["presets"] = synth::preset_names();
    return s.dump();
}

std::string WebApp::cytobands_json(const std::string& chrom) const {
    json out = json::array();
    for (const auto& b : app::Cytobands::builtin().of(chrom))
        out.push_back({{"start", b.start}, {"end", b.end}, {"name", b.name}, {"stain", b.stain}, {"shade", app::Cytobands::shade(b.stain)}});
    return out.dump();
}

const render::Image& WebApp::screenshot(int w, int h) {
    shot_ = {};
    if (!genome_ || !nav_ || !ctx_) return shot_;
    if (w <= 0 || h <= 0) w = width_, h = height_;
    try {
        render::Renderer shot(*ctx_, {w, h});
        const plan::RenderPlan p = nav_->plan(*genome_, params_);
        const frame::Frame f = frame::build_frame(*genome_, p, params_, assets_, {w, h}, *cache_);
        shot.draw(f);
        shot_ = shot.read_image();
        frame::burn_caption(shot_.rgba, shot_.width, shot_.height, f.generated);
        status_ = fmt::format("screenshot {}x{}, scale {:.2f}, {}", w, h, p.scale, scale::info(p.level).name);
    } catch (const std::exception& e) {
        error_ = fmt::format("screenshot: {}", e.what());
    }
    return shot_;
}

const render::Image& WebApp::read_canvas() {
    shot_ = {};
    if (!genome_ || !renderer_) return shot_;
    try {
        render_view(true);
        shot_ = renderer_->read_image();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width_, height_);
        renderer_->present(width_, height_);
    } catch (const std::exception& e) {
        error_ = fmt::format("reading the canvas: {}", e.what());
        shot_ = {};
    }
    return shot_;
}

app::ViewState WebApp::view_state() const {
    app::ViewState v;
    if (nav_ && genome_) app::set_view(v, *nav_, *genome_);
    v.genome = genome_name_;
    v.error = error_;
    v.scale_history = scale_history_;
    v.generated = frame_.generated;
    v.blank = blank_;
    v.instances = frame_.instances();
    return v;
}

std::string WebApp::script_load(const std::string& text, const std::string& name) {
    try {
        script_ = app::parse_script(text, name);
        return "";
    } catch (const std::exception& e) {
        script_.clear();
        return e.what();
    }
}

std::string WebApp::script_run(int i) {
    using Op = app::ScriptStep::Op;
    if (i < 0 || i >= script_size()) return json{{"kind", "quit"}}.dump();
    const app::ScriptStep& s = script_[static_cast<size_t>(i)];
    auto failed = [&](const std::string& why) { return json{{"kind", "failed"}, {"line", s.line}, {"message", why}}.dump(); };
    const json next = {{"kind", "next"}};
    switch (s.op) {
        case Op::Wheel: wheel(s.x, s.fine); return next.dump();
        case Op::Move: mouse_move(s.x * css_per_px_, s.y * css_per_px_); return next.dump();
        case Op::Click:
            mouse_move(s.x * css_per_px_, s.y * css_per_px_);
            mouse_button(0, true, s.x * css_per_px_, s.y * css_per_px_);
            mouse_button(0, false, s.x * css_per_px_, s.y * css_per_px_);
            return next.dump();
        case Op::Key:
            if (input_)
                if (auto a = input_->key(s.key)) handle(*a);
            touch();
            return next.dump();
        case Op::Type: return next.dump();
        case Op::Search: search(s.text); return next.dump();
        case Op::Mark: scale_history_.clear(); return next.dump();
        case Op::Expect: {
            const std::string why = app::check(s, view_state());
            return why.empty() ? next.dump() : failed(why);
        }
        case Op::Wait: return json{{"kind", "wait"}, {"seconds", s.x}}.dump();
        case Op::WaitIdle: return json{{"kind", "wait-idle"}}.dump();
        case Op::Drag:
            return json{{"kind", "drag"}, {"button", s.button == app::Button::Left ? 0 : s.button == app::Button::Middle ? 1 : 2},
                        {"x0", s.x}, {"y0", s.y}, {"x1", s.x1}, {"y1", s.y1}, {"steps", std::max(1, s.steps)}}.dump();
        case Op::Screenshot: return json{{"kind", "screenshot"}, {"path", s.text}, {"width", s.width}, {"height", s.height}}.dump();
        case Op::Open: return json{{"kind", "open"}, {"path", s.text}}.dump();
        case Op::ShowPanels: return next.dump();  // the page's panels are always shown
        case Op::Quit: return json{{"kind", "quit"}}.dump();
        default: return failed("this command is not in the browser build (the desktop viewer's tools, tracks, maps, memory marks)");
    }
}

}  // namespace st::web
