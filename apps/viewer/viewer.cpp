// The viewer's loop: window events to st_app's input mapper, the script
// replay, the rendering policy (lower resolution and no SSAO while the
// camera moves, one full-quality frame when it stops), the hover pick, and
// presenting the frame under the ImGui panels. GLFW and ImGui stay here
// and in panels.cpp; everything else is st_app, the frame layer and the
// renderer the CLI uses.
#include <epoxy/gl.h>  // before GLFW, which includes no GL header with GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/app/search.hpp"
#include "core/frame/caption.hpp"
#include "core/frame/pick.hpp"
#include "core/synth/fill.hpp"
#include "core/plot/colour_map.hpp"
#include "core/track/track_files.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/files.hpp"
#include "core/io/png.hpp"
#include "core/scale/semantic.hpp"
#include "scene.hpp"
#include "viewer_impl.hpp"
#include "../common/hover_view.hpp"
#include "core/frame/colours.hpp"
#include "core/io/directory_store.hpp"

namespace st::viewer {
namespace {

constexpr size_t kFrameTimesKept = 120;

// Resident memory of this process (Linux /proc; 0 elsewhere).
double resident_mb() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    long pages = 0, resident = 0;
    const int n = std::fscanf(f, "%ld %ld", &pages, &resident);
    std::fclose(f);
    return n == 2 ? static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0;
}

// The C heap as glibc sees it: in use, free inside it, and mapped on its own (MB).
std::string heap_summary() {
#if defined(__GLIBC__)
    const struct mallinfo2 m = mallinfo2();
    constexpr double kMb = 1024.0 * 1024.0;
    return fmt::format("; heap in use {:.1f} MB, free in the heap {:.1f} MB, of it mmapped {:.1f} MB", static_cast<double>(m.uordblks + m.hblkhd) / kMb,
                       static_cast<double>(m.fordblks) / kMb, static_cast<double>(m.hblkhd) / kMb);
#else
    return "";
#endif
}

Viewer* self(GLFWwindow* w) { return static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

std::optional<app::KeyEvent> key_event(int key, int mods) {
    app::KeyEvent k;
    k.shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (key == GLFW_KEY_EQUAL || key == GLFW_KEY_KP_ADD) k.key = app::Key::Plus;
    else if (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT) k.key = app::Key::Minus;
    else if (key == GLFW_KEY_PAGE_UP) k.key = app::Key::PageUp;
    else if (key == GLFW_KEY_PAGE_DOWN) k.key = app::Key::PageDown;
    else if (key == GLFW_KEY_HOME) k.key = app::Key::Home;
    else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) k = {app::Key::Digit, key - GLFW_KEY_0, k.shift};
    else if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9) k = {app::Key::Digit, key - GLFW_KEY_KP_0, k.shift};
    else if (key == GLFW_KEY_P) k.key = app::Key::Screenshot;
    else if (key == GLFW_KEY_K) k.key = app::Key::Keyframe;
    else if (key == GLFW_KEY_F1) k.key = app::Key::Help;
    else if (key == GLFW_KEY_ESCAPE) k.key = app::Key::Escape;
    else return std::nullopt;
    // Shift+= is '+' on most layouts: the step stays normal.
    if (key == GLFW_KEY_EQUAL) k.shift = false;
    return k;
}

std::string timestamped(const char* stem, const char* ext) {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
    return fmt::format("{}-{}.{}", stem, buf, ext);
}

}  // namespace

Viewer::Viewer(const ViewerOptions& o) : opt_(o), params_(o.view.params), caption_(o.view.caption) {
    if (!o.script.empty()) {
        script_ = app::parse_script(io::read_file(o.script), o.script);  // a bad script fails before the window opens
        scripted_ = true;
    }
}

Viewer::~Viewer() {
    renderer_.reset();
    if (win_) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(win_);
        glfwTerminate();
    }
}

bool Viewer::open_window() {
    glfwSetErrorCallback([](int code, const char* what) { spdlog::debug("GLFW error {}: {}", code, what); });
    if (!glfwInit()) {
        spdlog::error("view: no display to open a window on{} (render and tour work without one: scaletrotter render --help)",
                      std::getenv("DISPLAY") ? "" : " (DISPLAY is not set)");
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // high-DPI screens: the window keeps its size in points
    win_ = glfwCreateWindow(opt_.width, opt_.height, "ScaleTrotter", nullptr, nullptr);
    if (!win_) {
        spdlog::error("view: cannot open an OpenGL 3.3 window on this display");
        glfwTerminate();
        return false;
    }
    glfwMakeContextCurrent(win_);
    glfwSwapInterval(scripted_ ? 0 : 1);
    glfwSetWindowUserPointer(win_, this);
    // Ours first: ImGui's backend chains to the callbacks installed before it.
    glfwSetCursorPosCallback(win_, [](GLFWwindow* w, double x, double y) { self(w)->on_cursor(x, y); });
    glfwSetMouseButtonCallback(win_, [](GLFWwindow* w, int b, int a, int m) { self(w)->on_button(b, a, m); });
    glfwSetScrollCallback(win_, [](GLFWwindow* w, double dx, double dy) { self(w)->on_scroll(dx, dy); });
    glfwSetKeyCallback(win_, [](GLFWwindow* w, int k, int s, int a, int m) { self(w)->on_key(k, s, a, m); });
    glfwSetDropCallback(win_, [](GLFWwindow* w, int n, const char** p) { self(w)->on_drop(n, p); });
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is the program's, not a file beside it
    ImGui::StyleColorsLight();
    float xs = 1, ys = 1;
    glfwGetWindowContentScale(win_, &xs, &ys);
    if (xs > 1.01f) {
        ImGui::GetStyle().ScaleAllSizes(xs);
        ImGui::GetIO().FontGlobalScale = xs;
    }
    ImGui_ImplGlfw_InitForOpenGL(win_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    ctx_ = std::make_unique<render::CurrentContext>();
    glfwGetFramebufferSize(win_, &fb_w_, &fb_h_);
    glfwGetWindowSize(win_, &win_w_, &win_h_);
    spdlog::info("view: {} ({}x{} pixels)", ctx_->description(), fb_w_, fb_h_);
    return true;
}

int Viewer::run() {
    cli::prefer_llvmpipe_threads();
    if (!open_window()) return 1;
    try {
        assets_ = std::make_unique<cli::SceneAssets>(opt_.view.template_file, opt_.view.fasta_file);
        extras_ = cli::load_extras(opt_.view);
        genes_ = extras_->genes;
        assets_->set_overlay(&extras_->overlay);
    } catch (const std::exception& e) {
        spdlog::error("view: {}", e.what());
        return 1;
    }
    loader_.start(opt_.view.source, opt_.view.source.file.empty() ? "the built-in genome" : opt_.view.source.file);
    frame_loop();
    if (script_failed_) return 1;
    return 0;
}

void Viewer::frame_loop() {
    while (!glfwWindowShouldClose(win_) && !quit_) {
        if (!scripted_ && idle() && !loader_.busy()) glfwWaitEventsTimeout(0.25);
        else glfwPollEvents();
        const auto iteration_start = Clock::now();
        bool motion_frame = false;
        if (auto r = loader_.take()) {
            if (!r->genome) {
                set_error(fmt::format("cannot open {}: {}", r->source.empty() ? "the genome" : r->source, r->error));
            } else {
                for (const auto& n : r->notes) spdlog::info("{}", n);
                const bool first = !genome_;
                renderer_.reset();
                cache_ = std::make_unique<frame::FrameCache>();
                cache_->set_store(io::cache_dir_store());  // the view sets, made once per machine
                indices_.reset(r->genome.get());  // waits for a build over the old genome
                genome_ = std::move(r->genome);
                genome_name_ = r->source;
                try {
                    cli::resolve_highlights(*genome_, opt_.view, *extras_);
                } catch (const std::exception& e) {
                    set_error(e.what());
                    extras_->overlay.highlights.clear();
                }
                user_highlights_ = extras_->overlay.highlights;
                measure_first_.reset();
                measurement_.reset();
                neighbour_pick_.reset();
                map_.reset();
                map_chromosome_ = 0xFFFFFFFFu;
                map_row_ = map_hover_[0] = map_hover_[1] = -1;
                clear_neighbours();
                plan::Focus focus;
                try {
                    focus = plan::resolve_focus(*genome_, first && !opt_.view.focus.empty() ? plan::parse_focus(opt_.view.focus) : plan::FocusSpec{},
                                                params_);
                } catch (const std::exception& e) {
                    set_error(fmt::format("--focus: {}", e.what()));
                    focus = plan::resolve_focus(*genome_, {}, params_);
                }
                nav_.emplace(*genome_, focus, first ? opt_.start_scale : 0.0);
                nav_->set_offset(opt_.view.offset);
                input_.emplace(*nav_);
                renderer_ = std::make_unique<render::Renderer>(*ctx_, frame::Viewport{std::max(16, fb_w_), std::max(16, fb_h_)});
                if (profile_) renderer_->set_profiling(true);
                have_frame_ = false;
                hover_.reset();
                dirty_ = true;
                if (!first) error_.clear();
                status_ = fmt::format("loaded {}", genome_name_);
                spdlog::info("view: {}", status_);
            }
        }
        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last_tick_).count();
        last_tick_ = now;
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(win_, &fw, &fh);
        glfwGetWindowSize(win_, &win_w_, &win_h_);
        if (fw != fb_w_ || fh != fb_h_) {
            fb_w_ = fw;
            fb_h_ = fh;
            dirty_ = true;
            last_input_ = now;  // a resize drag is motion
        }
        step_script();
        if (indices_.take_finished() && neighbour_pick_) find_neighbours();
        if (nav_ && nav_->update(dt)) dirty_ = true;
        if (genome_ && renderer_ && fb_w_ >= 16 && fb_h_ >= 16) {
            try {
                const bool mv = moving();
                if (mv && dirty_) {
                    render_view(!opt_.adapt);
                    motion_frame = opt_.adapt;
                }
                else if (!mv && (dirty_ || !frame_full_)) render_view(true);
                update_hover();
            } catch (const std::exception& e) {
                set_error(fmt::format("drawing failed: {}", e.what()));
                dirty_ = false;
                frame_full_ = true;
            }
        }
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fb_w_, fb_h_);
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        if (have_frame_ && renderer_) renderer_->present(fb_w_, fb_h_);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        draw_panels();
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glfwSwapBuffers(win_);
        // What a motion frame costs is the whole turn of the loop: the frame,
        // the picking under the cursor, the panels and the swap, on the
        // thread that draws them all (about 10 ms besides the frame at
        // 1280x720 on llvmpipe, docs/BENCHMARKS.md).
        if (motion_frame) motion_.adapt(std::chrono::duration<double, std::milli>(Clock::now() - iteration_start).count());
    }
}

bool Viewer::moving() const {
    if (!nav_) return false;
    const double since = std::chrono::duration<double>(Clock::now() - last_input_).count();
    return nav_->animating() || (input_ && input_->dragging()) || app::settling(since, released_at_ == last_input_) || slider_active_;
}

bool Viewer::idle() const {
    return !loader_.busy() && genome_ && nav_ && !moving() && frame_full_ && !dirty_ && drag_left_ == 0 && !indices_.busy();
}

void Viewer::render_view(bool full) {
    // A motion frame at full quality is the full frame of its camera: none
    // is drawn again when the camera comes to rest.
    const bool motion = !full;
    full = motion_.draws_full(full);
    const frame::Viewport size = motion_.size(fb_w_, fb_h_, full);
    const int w = size.width, h = size.height;
    renderer_->resize(size);
    const auto t0 = Clock::now();
    plan::RenderPlan p = nav_->hover_plan(*genome_, params_, hover_.target());
    frame_ = frame::build_frame(*genome_, p, motion_.params(params_, full), assets_->get(), size, *cache_);
    blank_ = p.blank() ? fmt::format("{}: this genome has no data for this level (its finest level is {}){}",
                                     scale::info(p.level).name, level_name(genome_->finest()),
                                     synth::can_fill(*genome_) ? "; generated detail is off (--no-generate)" : "")
                       : "";
    const auto t1 = Clock::now();
    if (motion_.drops_ssao(full)) app::MotionQuality::drop_ssao(frame_);
    const auto stats = renderer_->draw(frame_);
    glFinish();  // the frame time is the frame's, not the next swap's
    const auto t2 = Clock::now();
    build_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
    frame_ms_ = std::chrono::duration<double, std::milli>(t2 - t0).count();
    frame_times_.push_back(frame_ms_);
    if (frame_times_.size() > kFrameTimesKept) frame_times_.pop_front();
    spheres_ = stats.spheres;
    if (profile_)  // ST_RENDER_PROFILE=1, as for render: each frame's passes
        spdlog::info("{} frame {}x{}: frame layer {:.1f} ms, spheres {:.1f} ms, SSAO {:.1f} ms, composite and outline {:.1f} ms, rest {:.1f} ms",
                     motion ? (full ? "motion (full quality)" : "motion") : "full", w, h, build_ms_, stats.pass_ms[render::kPassSpheres], stats.pass_ms[render::kPassSsao],
                     stats.pass_ms[render::kPassComposite], stats.pass_ms[render::kPassOther]);
    have_frame_ = true;
    const bool was_full = frame_full_;
    frame_full_ = full;
    dirty_ = false;
    scale_history_.push_back(p.scale);
    frames_.push_back({std::chrono::duration<double>(t2 - started_).count(), frame_ms_, std::chrono::duration<double>(t2 - last_input_).count(),
                       full, motion, false, w, h});
    if (full) hover_.moved();  // what is under the cursor may have changed (only full frames: no ping-pong with coarser motion frames)
    if (full && (!motion || !was_full)) {
#if defined(__GLIBC__)
        // The motion frames' render targets change size with the budget: hand
        // the freed memory back once the view has settled (glibc keeps it).
        malloc_trim(0);
#endif
    }
}

void Viewer::note_recomposite() {
    const auto now = Clock::now();
    frame_times_.push_back(frame_ms_);
    if (frame_times_.size() > kFrameTimesKept) frame_times_.pop_front();
    frames_.push_back({std::chrono::duration<double>(now - started_).count(), frame_ms_, std::chrono::duration<double>(now - last_input_).count(),
                       frame_full_, false, true, renderer_->width(), renderer_->height()});
}

frame::PickResult Viewer::pick_at(double x, double y) {
    if (!have_frame_ || !renderer_) return {};
    return apps::pick_at(*renderer_, *genome_, frame_, x, y, win_w_, win_h_);
}

void Viewer::update_hover() {
    const bool over_ui = ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse && !scripted_;
    const bool inside = cursor_x_ >= 0 && cursor_y_ >= 0 && cursor_x_ < win_w_ && cursor_y_ < win_h_;
    const bool on_view = !over_ui && inside && !(input_ && input_->dragging());
    if (apps::follow_cursor(hover_, on_view, dirty_, *genome_, *nav_, [&] { return pick_at(cursor_x_, cursor_y_); },
                            genes_->fits(genome_->assembly) ? genes_ : nullptr, opt_.view.template_file.empty()))
        rehighlight();
}

void Viewer::rehighlight() {
    if (const auto ms = apps::shade_highlight(renderer_.get(), frame_, dirty_, have_frame_, frame_full_, *genome_, *nav_, params_, hover_)) {
        frame_ms_ = *ms;
        note_recomposite();
    }
}

void Viewer::on_cursor(double x, double y) {
    cursor_x_ = x;
    cursor_y_ = y;
    hover_.moved();
    if (!input_) return;
    const bool was = input_->dragging();
    input_->move(x, y, win_h_);
    if (input_->dragging() || was) {
        last_input_ = Clock::now();
        dirty_ = true;
    }
}

void Viewer::on_button(int button, int action, int) {
    if (!input_ || scripted_) return;
    if (action == GLFW_PRESS && ImGui::GetIO().WantCaptureMouse) return;
    const app::Button b = button == GLFW_MOUSE_BUTTON_LEFT ? app::Button::Left
                          : button == GLFW_MOUSE_BUTTON_RIGHT ? app::Button::Right
                                                               : app::Button::Middle;
    double x = 0, y = 0;
    glfwGetCursorPos(win_, &x, &y);
    last_input_ = Clock::now();
    if (action == GLFW_PRESS) {
        input_->press(b, x, y);
    } else {
        const bool ends_pan = input_->ends_pan(b);
        if (auto a = input_->release(b, x, y, *genome_, params_)) handle(*a);
        released_at_ = last_input_;  // the drag is over: the full frame need not wait
        if (ends_pan) dirty_ = true;
    }
    // No new frame for the button itself: a click's action asks for one
    // (handle), a pan's end for its new focus, and a drag's last motion
    // frame, if coarser, is followed by a full one (the loop); a
    // full-quality one is that frame already.
}

void Viewer::on_scroll(double, double dy) {
    if (!input_ || scripted_ || ImGui::GetIO().WantCaptureMouse) return;
    input_->wheel(dy, glfwGetKey(win_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(win_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS);
    last_input_ = Clock::now();
}

void Viewer::on_key(int key, int, int action, int mods) {
    if (scripted_ || (action != GLFW_PRESS && action != GLFW_REPEAT) || ImGui::GetIO().WantCaptureKeyboard) return;
    const auto k = key_event(key, mods);
    if (!k) return;
    if (!input_) {
        if (k->key == app::Key::Escape) quit_ = true;
        if (k->key == app::Key::Help) show_help_ = !show_help_;
        return;
    }
    if (auto a = input_->key(*k)) handle(*a);
    last_input_ = Clock::now();
}

void Viewer::on_drop(int count, const char** paths) {
    if (count > 0) open_file(paths[0]);
}

void Viewer::handle(const app::AppAction& a) {
    switch (a.kind) {
        case app::AppAction::Kind::Click: {
            const auto hit = pick_at(a.x, a.y);
            mark_map_row(hit);
            if (tool_ != Tool::Navigate) {
                tool_click(hit);
                break;
            }
            try {
                if (nav_->click(*genome_, hit, params_)) {
                    const auto spec = nav_->focus_spec(*genome_);
                    status_ = fmt::format("focus: {}", app::range_label(spec.chromosome, {static_cast<uint32_t>(std::max<int64_t>(spec.bp, 0)),
                                                                                          static_cast<uint32_t>(std::max<int64_t>(spec.bp, 0))}));
                }
            } catch (const std::exception& e) {
                set_error(e.what());
            }
            hover_.reset();
            dirty_ = true;
            break;
        }
        case app::AppAction::Kind::Screenshot: {
            const std::string path = shot_path_.empty() ? timestamped("scaletrotter", "png") : shot_path_;
            status_ = screenshot(path, 0, 0);
            break;
        }
        case app::AppAction::Kind::Keyframe: add_keyframe(); break;
        case app::AppAction::Kind::Help: show_help_ = !show_help_; break;
        case app::AppAction::Kind::Quit: quit_ = true; break;
    }
}

void Viewer::open_file(const std::string& path) {
    if (loader_.busy()) {
        set_error("a genome is still loading; try again when it is done");
        return;
    }
    cli::GenomeOptions o = opt_.view.source;
    o.file = path;
    o.format = "auto";
    loader_.start(o, path);
    status_ = fmt::format("opening {}", path);
}

std::string Viewer::screenshot(const std::string& path, int w, int h) {
    if (!genome_ || !nav_) return "nothing to take a screenshot of yet";
    if (w <= 0 || h <= 0) {
        w = fb_w_;
        h = fb_h_;
    }
    try {
        // Re-rendered offscreen at full quality, whatever the window showed.
        render::Renderer shot(*ctx_, {w, h});
        const plan::RenderPlan p = nav_->plan(*genome_, params_);
        const frame::Frame f = frame::build_frame(*genome_, p, params_, assets_->get(), {w, h}, *cache_);
        shot.draw(f);
        render::Image img = shot.read_image();
        if (caption_) frame::burn_caption(img.rgba, img.width, img.height, f.generated);
        io::write_png(path, img.width, img.height, img.rgba);
        const std::string msg = fmt::format("wrote {} ({}x{}, scale {:.2f}, {})", path, w, h, p.scale, scale::info(p.level).name);
        spdlog::info("view: {}", msg);
        return msg;
    } catch (const std::exception& e) {
        set_error(fmt::format("screenshot {}: {}", path, e.what()));
        return "";
    }
}

void Viewer::add_keyframe() {
    if (!nav_) return;
    keyframes_.push_back({nav_->scale(), nav_->offset(), nav_->azimuth_deg() + params_.azimuth_deg,
                          nav_->elevation_deg() + params_.elevation_deg, nav_->focus_spec(*genome_), -1});
    status_ = fmt::format("keyframe {} added (File > Save keyframes)", keyframes_.size());
}

void Viewer::set_error(const std::string& e) {
    error_ = e;
    spdlog::error("view: {}", e);
}

void Viewer::do_search(const std::string& text) {
    if (!genome_ || !nav_) return;
    try {
        const app::SearchHit hit = app::search(text, *genome_, *genes_);
        nav_->focus_on(*genome_, hit.spec, params_, static_cast<double>(scale::Semantic::Chromosome));
        status_ = "found " + hit.label;
        search_hint_.clear();
        error_.clear();
        hover_.reset();
        dirty_ = true;
        last_input_ = Clock::now();
    } catch (const std::exception& e) {
        search_hint_ = e.what();
        set_error(e.what());
    }
}

void Viewer::tool_click(const frame::PickResult& hit) {
    const auto e = query::picked_element(hit);
    if (!e) {
        status_ = "nothing there to pick";
        return;
    }
    if (tool_ == Tool::Measure) {
        if (!measure_first_ || measurement_) {
            measure_first_ = e;
            measurement_.reset();
            status_ = "measure: click a second element";
        } else {
            measurement_ = query::measure(*genome_, *measure_first_, *e);
            status_ = "measured " + query::measurement_label(*genome_, *measurement_);
            spdlog::info("view: {}", status_);
        }
        return;
    }
    neighbour_pick_ = e;
    find_neighbours();
}

void Viewer::clear_neighbours() {
    neighbour_rows_.clear();
    neighbour_count_ = -1;
    neighbour_centre_.reset();
    neighbour_highlights_.clear();
    refresh_highlights();
}

void Viewer::refresh_highlights() {
    auto& h = extras_->overlay.highlights;
    h = user_highlights_;
    h.insert(h.end(), neighbour_highlights_.begin(), neighbour_highlights_.end());
    if (map_ && map_hover_[0] >= 0) {
        h.push_back(query::map_bin_highlight(*genome_, *map_, map_hover_[0]));
        if (map_hover_[1] != map_hover_[0]) h.push_back(query::map_bin_highlight(*genome_, *map_, map_hover_[1]));
    }
    dirty_ = true;
}

// The map of the focus chromosome copy at about kMapBins bins, made again
// when the focus moves to another copy.
void Viewer::update_map() {
    const uint32_t c = nav_->focus().chromosome;
    if (map_chromosome_ == c) return;
    map_chromosome_ = c;
    map_.reset();
    map_row_ = map_hover_[0] = map_hover_[1] = -1;
    const auto& ch = genome_->chromosomes[c];
    try {
        map_ = query::distance_map(*genome_, query::Region{c, 0, ch.length}, query::coarse_resolution(ch.length, kMapBins));
        map_max_nm_ = 0;
        for (float d : map_->distance_nm)
            if (std::isfinite(d)) map_max_nm_ = std::max(map_max_nm_, d);
    } catch (const std::exception& e) {
        set_error(fmt::format("distance map: {}", e.what()));
    }
    refresh_highlights();
}

void Viewer::hover_map_cell(int i, int j) {
    if (map_ && (i >= map_->n || j >= map_->n)) i = j = -1;
    if (i == map_hover_[0] && j == map_hover_[1]) return;
    map_hover_[0] = i;
    map_hover_[1] = j;
    refresh_highlights();
    last_input_ = Clock::now();
}

// A click in the view on an element of the map's copy marks the row of its bin.
void Viewer::mark_map_row(const frame::PickResult& hit) {
    if (!map_ || !hit.hit() || hit.chromosome != map_->region.chromosome) return;
    const Range r = genomic_range(*genome_, hit.level, hit.element);
    map_row_ = query::map_bin_of(*map_, r.begin + (r.end - r.begin) / 2);
}

// The elements within the radius of the picked element, at its level, lit
// up through the overlay's highlights and listed in the Tools panel.
void Viewer::find_neighbours() {
    if (!neighbour_pick_ || !genome_) return;
    const LevelId l = neighbour_pick_->level;
    try {
        const query::SpatialIndex* index = indices_.get(l);
        if (!index) {  // being built: find_neighbours() again when it is there
            status_ = fmt::format("indexing the {} level for the neighbours (once per genome)...", level_name(l));
            return;  // the panels show the status; the view has nothing new to draw
        }
        query::NeighbourOptions o;
        o.radius_nm = radius_nm_;
        const query::RegionSet r = query::element_region(*genome_, *neighbour_pick_);
        const query::Neighbours n =
            query::neighbours(*genome_, *index, l, r, o, genes_->fits(genome_->assembly) ? genes_ : nullptr);
        neighbour_rows_ = query::neighbour_rows(*genome_, n);
        neighbour_count_ = 0;
        for (const auto& c : n.copies) neighbour_count_ += static_cast<int64_t>(c.elements);
        const Vec3 p = genome_->level(l).pos[neighbour_pick_->element];
        neighbour_centre_ = query::Point3{p.x, p.y, p.z};
        neighbour_highlights_ = query::neighbour_highlights(*genome_, n);
        refresh_highlights();
        status_ = fmt::format("{} {} within {:.0f} nm of {} in {} runs", neighbour_count_, level_name(l), radius_nm_, r.text,
                              neighbour_rows_.size());
        spdlog::info("view: {}", status_);
    } catch (const std::exception& e) {
        set_error(fmt::format("neighbours: {}", e.what()));
    }
    dirty_ = true;
    last_input_ = Clock::now();
}

void Viewer::open_track(const std::string& path) {
    try {
        auto t = std::make_unique<track::Track>(track::load_track(path));
        spdlog::info("view: track {} from {}: {} intervals", t->name, path, t->interval_count());
        status_ = fmt::format("track {} ({} intervals)", t->name, t->interval_count());
        extras_->track = std::move(t);
        extras_->overlay.track = extras_->track.get();
        if (extras_->overlay.map.empty()) frame::set_colour_map(extras_->overlay, extras_->overlay.colour_map.empty() ? std::string(plot::kDefaultColourMap)
                                                                                                                  : extras_->overlay.colour_map);
        error_.clear();
    } catch (const std::exception& e) {
        set_error(fmt::format("track {}: {}", path, e.what()));
    }
    dirty_ = true;
}

void Viewer::set_colour_map(const std::string& name) {
    try {
        frame::set_colour_map(extras_->overlay, name);
    } catch (const std::exception& e) {
        set_error(e.what());
    }
    dirty_ = true;
}

void Viewer::set_track_range(double lo, double hi) {
    extras_->overlay.scale = {false, lo, hi};
    dirty_ = true;
}

app::ViewState Viewer::view_state() const {
    app::ViewState v;
    if (nav_ && genome_) app::set_view(v, *nav_, *genome_);
    v.genome = genome_name_;
    v.error = error_;
    v.scale_history = scale_history_;
    v.rss_mb = resident_mb();
    v.rss_marked_mb = rss_marked_mb_;
    v.generated = frame_.generated;
    v.blank = blank_;
    v.instances = frame_.instances();
    v.measured_nm = measurement_ ? measurement_->distance_nm : -1;
    v.neighbours = neighbour_count_;
    v.map_row = map_row_;
    v.highlights = extras_ ? extras_->overlay.highlights.size() : 0;
    if (frame_.track) v.track = frame_.track->name, v.colour_map = frame_.track->colour_map;
    return v;
}

void Viewer::step_script() {
    if (!scripted_ || quit_) return;
    const auto now = Clock::now();
    if (!genome_ && (loader_.busy() || error_.empty())) return;  // the first genome first
    if (!genome_) {
        spdlog::error("script: no genome could be loaded: {}", error_);
        script_failed_ = quit_ = true;
        return;
    }
    if (drag_left_ > 0) {
        const double u = 1.0 - static_cast<double>(drag_left_ - 1) / drag_.steps;
        const double x = drag_.x + (drag_.x1 - drag_.x) * u, y = drag_.y + (drag_.y1 - drag_.y) * u;
        on_cursor(x, y);
        last_input_ = now;
        if (--drag_left_ == 0) {
            input_->release(drag_.button, drag_.x1, drag_.y1, *genome_, params_);
            released_at_ = now;
        }
        dirty_ = true;
        return;
    }
    if (now < wait_until_) return;
    if (waiting_idle_) {
        if (!idle()) {
            if (std::chrono::duration<double>(now - idle_wait_since_).count() > kScriptIdleTimeout_s) {
                spdlog::error("script line {}: wait-idle: still busy after {} s", script_[script_at_ - 1].line, kScriptIdleTimeout_s);
                script_failed_ = quit_ = true;
            }
            return;
        }
        waiting_idle_ = false;
    }
    while (script_at_ < script_.size() && !quit_) {
        const app::ScriptStep& s = script_[script_at_++];
        using Op = app::ScriptStep::Op;
        switch (s.op) {
            case Op::Wheel:
                input_->wheel(s.x, s.fine);
                last_input_ = now;
                return;  // one input event per frame, as a hand gives them
            case Op::Move: on_cursor(s.x, s.y); return;
            case Op::Click:
                on_cursor(s.x, s.y);
                input_->press(app::Button::Left, s.x, s.y);
                if (auto a = input_->release(app::Button::Left, s.x, s.y, *genome_, params_)) handle(*a);
                last_input_ = now;
                return;
            case Op::Drag:
                drag_ = s;
                on_cursor(s.x, s.y);
                input_->press(s.button, s.x, s.y);
                drag_left_ = s.steps;
                return;
            case Op::Key:
                if (auto a = input_->key(s.key)) handle(*a);
                last_input_ = now;
                return;
            case Op::Type: search_text_ = s.text; break;
            case Op::Search:
                search_text_ = s.text;
                do_search(s.text);
                return;
            case Op::Open: open_file(s.text); return;
            case Op::Wait: wait_until_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.x)); return;
            case Op::WaitIdle:
                waiting_idle_ = true;
                idle_wait_since_ = now;
                return;
            case Op::Screenshot: screenshot(s.text, s.width, s.height); break;
            case Op::Mark:
                scale_history_.clear();
                frames_.clear();
                break;
            case Op::FrameTimes: {
                nlohmann::json j = nlohmann::json::array();
                for (const auto& f : frames_)
                    j.push_back({{"at_s", f.at_s}, {"ms", f.ms}, {"since_input_s", f.since_input_s}, {"full", f.full}, {"motion", f.motion}, {"recomposite", f.recomposite}, {"width", f.width}, {"height", f.height}});
                try {
                    io::AtomicFile out(s.text);
                    out.write(j.dump() + "\n");
                    out.commit();
                } catch (const std::exception& e) {
                    set_error(e.what());
                }
                break;
            }
            case Op::MarkMemory:
            case Op::LogMemory: {
                const double rss = resident_mb();
                if (s.op == Op::MarkMemory) rss_marked_mb_ = rss;
                spdlog::info("script line {}: resident memory {:.1f} MB (frame cache {:.1f} MB in {} entries, GPU {:.1f} MB{})", s.line, rss,
                             cache_ ? static_cast<double>(cache_->bytes()) / (1 << 20) : 0.0, cache_ ? cache_->entries() : 0,
                             renderer_ ? static_cast<double>(renderer_->gpu_stats().bytes) / (1 << 20) : 0.0, heap_summary());
                break;
            }
            case Op::Expect: {
                const std::string fail = app::check(s, view_state());
                if (!fail.empty()) {
                    spdlog::error("script {}: {}", opt_.script, fail);
                    script_failed_ = quit_ = true;
                    return;
                }
                if (s.text == "memory-within")
                    spdlog::info("script line {}: resident memory {:.1f} MB, {:.1f} MB at mark-memory: within {}%", s.line, resident_mb(),
                                 rss_marked_mb_, s.args[0]);
                else
                    spdlog::info("script line {}: expect {} holds", s.line, s.text);
                break;
            }
            case Op::Tool:
                tool_ = s.text == "measure" ? Tool::Measure : s.text == "neighbours" ? Tool::Neighbours : Tool::Navigate;
                break;
            case Op::Radius:
                radius_nm_ = s.x;
                find_neighbours();
                break;
            case Op::Track: open_track(s.text); return;
            case Op::ColourMap: set_colour_map(s.text); return;
            case Op::TrackRange: set_track_range(s.x, s.x1); return;
            case Op::Map: update_map(); break;
            case Op::ShowPanels: expand_panels_ = true; break;
            case Op::MapHover: hover_map_cell(static_cast<int>(s.x), static_cast<int>(s.y)); return;
            case Op::Quit: quit_ = true; return;
        }
    }
    if (script_at_ >= script_.size()) quit_ = true;
}

int run_viewer(const ViewerOptions& o) {
    Viewer v(o);
    return v.run();
}

}  // namespace st::viewer
