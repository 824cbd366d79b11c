// The page's viewer: the state of `scaletrotter view` without GLFW or ImGui
// (the page's panels are HTML, app.js): a genome, the Navigator and the
// InputMapper of st_app, the frame layer and the renderer on the page's
// WebGL 2 context. app.js calls it through the C functions of web_main.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/app/describe.hpp"
#include "core/app/genes.hpp"
#include "core/app/hover.hpp"
#include "core/app/input.hpp"
#include "core/app/motion.hpp"
#include "core/app/navigator.hpp"
#include "core/app/script.hpp"
#include "core/frame/build_frame.hpp"
#include "core/frame/cache.hpp"
#include "core/model/genome.hpp"
#include "core/scale/params.hpp"
#include "core/synth/generator.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"

namespace st::web {

using Clock = std::chrono::steady_clock;

// While the camera moves frames follow app::MotionQuality (core/app/motion.hpp), as in the desktop viewer.
inline constexpr double kMotionBudgetMs = 120;  // a page's goal: 5 frames per second or more with the browser's own work

// The generator's options for a preset, the same in the page and its worker.
bool generator_options(const std::string& preset, synth::GeneratorOptions& o);

class WebApp {
public:
    WebApp();  // no GL yet: the genome can be made before the context exists
    // The canvas's WebGL 2 context is current: draw with it from now on.
    void attach_gl();
    ~WebApp();

    // The built-in genome of a generator preset ("human", "mini", ...), in
    // steps so that the page stays responsive and shows the progress: start
    // ("" or the error), then generate_step until it returns 1 (done; the
    // genome is installed) or -1 (the error is in state's "error");
    // otherwise the fraction done, 0..1, after about `budget_ms` of work.
    std::string generate_start(const std::string& preset);
    double generate_step(double budget_ms);
    // Chromosomes placed by the page's Web Worker, a Placer job in its own
    // module (synth::GenerationJob): claim one for it (-1 when none is
    // left), copy its finest positions to slot, then placed. place_here
    // places a claimed one in this module (a worker that failed). waiting:
    // nothing is left to step, but the worker has chromosomes out.
    int generate_claim();
    std::span<Vec3> generate_slot(int t);
    void generate_placed(int t);
    void generate_place_here(int t);
    bool generate_waiting() const;
    // A user's file from bytes (every format the readers know); on an error
    // the current genome stays and the error is returned.
    std::string open(std::span<const uint8_t> bytes, const std::string& name);

    void resize(int width_px, int height_px, double css_per_px);
    // One animation frame: advances the camera, draws when something changed.
    // True when the canvas was drawn to.
    bool tick();

    // Input in CSS pixels of the canvas (top row 0).
    void mouse_move(double x, double y);
    void mouse_button(int button, bool down, double x, double y);  // 0 left, 1 middle, 2 right (DOM numbering)
    void wheel(double notches, bool shift);
    void key(const std::string& name, bool shift);  // st_app's key names ("+", "home", "3")
    void mouse_leave();

    // Panels.
    std::string search(const std::string& text);  // "" or why nothing was found
    std::string complete(const std::string& prefix) const;  // JSON list of {symbol, description}
    void go_to_scale(double s);
    void set_scale(double s);
    void set_offset(double o);
    void home();
    std::string set_param(const std::string& name, double value);  // "" or the problem
    void reset_params();
    std::string load_params(const std::string& json);
    std::string params_json() const;  // the panel: every parameter with its value, default and range
    std::string params_file() const;  // the current parameters as a preset file (--params FILE reads it)
    std::string use_preset(const std::string& name);  // "teaching", "expert"
    void set_histones(bool on);
    void set_ssao(int quality);  // 0 off, 1 low, 2 full
    // The view from a shared link: focus "chr7:55000000", scale, offset.
    std::string set_view(const std::string& focus, double scale, double offset);

    // Everything the panels show, as JSON (level, scale, focus, hover, frame times, errors).
    std::string state_json() const;
    std::string static_json() const;  // once per genome: chromosomes and colours, the level names
    std::string cytobands_json(const std::string& chrom) const;

    // A full-quality frame at width x height (0: the canvas's), read back as
    // RGBA, top row first, for the page to save as PNG.
    const render::Image& screenshot(int width_px, int height_px);

    // The test hook: the frame the canvas shows now drawn at full quality
    // (as when the camera settles), then read back.
    const render::Image& read_canvas();
    const render::Image& last_image() const { return shot_; }

    // Script replay (the viewer's format, core/app/script.hpp): app.js loads
    // a script, then runs its steps in order; a step that needs time or the
    // page (wait, wait-idle, drag, screenshot, open) comes back as JSON for
    // app.js to do: {"kind": "next" | "wait" | "wait-idle" | "drag" |
    // "screenshot" | "open" | "quit" | "failed", ...}.
    std::string script_load(const std::string& text, const std::string& name);
    int script_size() const { return static_cast<int>(script_.size()); }
    std::string script_run(int i);
    // Loaded, still, and the full-quality frame drawn.
    bool idle() const { return genome_ && nav_ && !moving() && frame_full_ && !dirty_; }

private:
    void install(Genome g, const std::string& name, const std::vector<std::string>& notes);
    void render_view(bool full);
    void adapt_motion(Clock::time_point now);
    frame::PickResult pick_at(double x, double y);
    void update_hover();
    void rehighlight();
    void note_recomposite();  // a frame record for a recomposite (the viewer's frame times)
    void handle(const app::AppAction& a);
    bool moving() const;
    app::ViewState view_state() const;
    void touch() { last_input_ = Clock::now(); dirty_ = true; }

    std::unique_ptr<render::CurrentContext> ctx_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<frame::FrameCache> cache_;
    frame::Assets assets_;
    std::unique_ptr<Genome> genome_;
    std::string genome_name_;
    std::vector<std::string> notes_;
    std::optional<app::Navigator> nav_;
    std::optional<app::InputMapper> input_;
    const app::GeneTable* genes_ = &app::GeneTable::builtin();
    scale::ScaleParams params_;
    int ssao_ = 2;

    frame::Frame frame_;
    int width_ = 0, height_ = 0;  // canvas, device pixels
    double css_per_px_ = 1;       // CSS pixels per device pixel
    bool have_frame_ = false, frame_full_ = false, dirty_ = true;
    double frame_ms_ = 0, build_ms_ = 0, full_ms_ = 0;
    app::MotionQuality motion_{kMotionBudgetMs};
    int frame_w_ = 0, frame_h_ = 0;
    uint64_t spheres_ = 0, frames_ = 0;
    Clock::time_point last_input_ = Clock::now(), last_tick_ = Clock::now(), last_motion_{};
    Clock::time_point released_at_{};  // of the last button let go (== last_input_: nothing since)
    bool recomposited_ = false;        // the last frame was shaded again this tick: present it
    double cursor_x_ = -1, cursor_y_ = -1;  // device pixels
    app::Hover hover_;  // what is under the cursor: the tooltip and the highlight's target
    std::string error_, status_, blank_;
    render::Image shot_;
    std::unique_ptr<synth::GenerationJob> job_;
    std::string job_preset_;
    Clock::time_point job_started_;
    std::vector<app::ScriptStep> script_;
    std::vector<double> scale_history_;  // per drawn frame since the script's last mark
};

}  // namespace st::web
