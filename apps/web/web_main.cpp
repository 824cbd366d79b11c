// The module's C interface for app.js: one WebApp on the page's canvas
// (#view, WebGL 2). Strings returned are valid until the next call that
// returns one; app.js copies them at once (UTF8ToString).
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <cstdio>
#include <memory>
#include <string>

#include "core/synth/generator.hpp"
#include "web_app.hpp"

namespace {

std::unique_ptr<st::web::WebApp> g_app;
std::string g_text;  // the last string handed to JavaScript

// The worker's side (gen_worker.js): a Placer job, no WebApp and no GL.
std::unique_ptr<st::synth::GenerationJob> g_placer;
std::vector<st::Vec3> g_placed;

const char* hand(std::string s) {
    g_text = std::move(s);
    return g_text.c_str();
}

}  // namespace

extern "C" {

// Creates the WebGL 2 context on the canvas (and the viewer, unless
// st_generate_start made it); "" or the error.
EMSCRIPTEN_KEEPALIVE const char* st_init(const char* canvas_selector) {
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;
    a.minorVersion = 0;
    a.alpha = false;
    a.depth = false;    // the renderer draws into its own targets
    a.stencil = false;
    a.antialias = false;
    a.preserveDrawingBuffer = false;
    a.powerPreference = EM_WEBGL_POWER_PREFERENCE_HIGH_PERFORMANCE;
    const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx = emscripten_webgl_create_context(canvas_selector, &a);
    if (ctx <= 0) return hand("this browser gives no WebGL 2 context (ScaleTrotter needs WebGL 2)");
    emscripten_webgl_make_context_current(ctx);
    try {
        if (!g_app) g_app = std::make_unique<st::web::WebApp>();
        g_app->attach_gl();
    } catch (const std::exception& e) {
        return hand(e.what());
    }
    return hand("");
}

// May come before st_init: the genome is made while the context starts.
EMSCRIPTEN_KEEPALIVE const char* st_generate_start(const char* preset) {
    if (!g_app) g_app = std::make_unique<st::web::WebApp>();
    return hand(g_app->generate_start(preset));
}
EMSCRIPTEN_KEEPALIVE double st_generate_step(double budget_ms) { return g_app->generate_step(budget_ms); }
// Chromosomes placed by the worker (WebApp::generate_claim and the rest).
EMSCRIPTEN_KEEPALIVE int st_generate_claim() { return g_app->generate_claim(); }
EMSCRIPTEN_KEEPALIVE void* st_generate_slot(int t) { return g_app->generate_slot(t).data(); }
EMSCRIPTEN_KEEPALIVE int st_generate_slot_bytes(int t) { return static_cast<int>(g_app->generate_slot(t).size_bytes()); }
EMSCRIPTEN_KEEPALIVE void st_generate_placed(int t) { g_app->generate_placed(t); }
EMSCRIPTEN_KEEPALIVE void st_generate_place_here(int t) { g_app->generate_place_here(t); }
EMSCRIPTEN_KEEPALIVE int st_generate_waiting() { return g_app->generate_waiting() ? 1 : 0; }

// In the worker: a Placer job for the preset ("" or the error), then the
// finest positions of chromosome t (the pointer, valid until the next
// call; null on an error, in st_placer_error) and their size in bytes.
EMSCRIPTEN_KEEPALIVE const char* st_placer_start(const char* preset) {
    st::synth::GeneratorOptions o;
    if (!st::web::generator_options(preset, o)) return hand(std::string("unknown preset ") + preset);
    try {
        g_placer = std::make_unique<st::synth::GenerationJob>(o, st::synth::Progress{},
                                                               st::synth::GenerationJob::Role::Placer);
    } catch (const std::exception& e) {
        return hand(e.what());
    }
    return hand("");
}
EMSCRIPTEN_KEEPALIVE const void* st_placer_place(int t) {
    try {
        if (!g_placer || t < 0) throw std::logic_error("no placer job");
        g_placed = g_placer->place(static_cast<size_t>(t));
    } catch (const std::exception& e) {
        hand(e.what());
        return nullptr;
    }
    return g_placed.data();
}
EMSCRIPTEN_KEEPALIVE int st_placer_bytes() { return static_cast<int>(g_placed.size() * sizeof(st::Vec3)); }
EMSCRIPTEN_KEEPALIVE const char* st_placer_error() { return g_text.c_str(); }

// Opens a file's bytes (malloc'd by the caller, freed here).
EMSCRIPTEN_KEEPALIVE const char* st_open(uint8_t* bytes, int size, const char* name) {
    std::string r = g_app->open({bytes, static_cast<size_t>(size)}, name);
    free(bytes);
    return hand(std::move(r));
}

EMSCRIPTEN_KEEPALIVE void st_resize(int w, int h, double css_per_px) { g_app->resize(w, h, css_per_px); }
EMSCRIPTEN_KEEPALIVE int st_tick() { return g_app->tick() ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE void st_mouse_move(double x, double y) { g_app->mouse_move(x, y); }
EMSCRIPTEN_KEEPALIVE void st_mouse_button(int b, int down, double x, double y) { g_app->mouse_button(b, down != 0, x, y); }
EMSCRIPTEN_KEEPALIVE void st_mouse_leave() { g_app->mouse_leave(); }
EMSCRIPTEN_KEEPALIVE void st_wheel(double notches, int shift) { g_app->wheel(notches, shift != 0); }
EMSCRIPTEN_KEEPALIVE void st_key(const char* name, int shift) { g_app->key(name, shift != 0); }
EMSCRIPTEN_KEEPALIVE const char* st_search(const char* text) { return hand(g_app->search(text)); }
EMSCRIPTEN_KEEPALIVE const char* st_complete(const char* prefix) { return hand(g_app->complete(prefix)); }
EMSCRIPTEN_KEEPALIVE void st_go_to_scale(double s) { g_app->go_to_scale(s); }
EMSCRIPTEN_KEEPALIVE void st_set_scale(double s) { g_app->set_scale(s); }
EMSCRIPTEN_KEEPALIVE void st_set_offset(double o) { g_app->set_offset(o); }
EMSCRIPTEN_KEEPALIVE void st_home() { g_app->home(); }
EMSCRIPTEN_KEEPALIVE const char* st_set_param(const char* name, double v) { return hand(g_app->set_param(name, v)); }
EMSCRIPTEN_KEEPALIVE void st_reset_params() { g_app->reset_params(); }
EMSCRIPTEN_KEEPALIVE const char* st_load_params(const char* json) { return hand(g_app->load_params(json)); }
EMSCRIPTEN_KEEPALIVE const char* st_params() { return hand(g_app->params_json()); }
EMSCRIPTEN_KEEPALIVE const char* st_params_file() { return hand(g_app->params_file()); }
EMSCRIPTEN_KEEPALIVE const char* st_use_preset(const char* name) { return hand(g_app->use_preset(name)); }
EMSCRIPTEN_KEEPALIVE void st_set_histones(int on) { g_app->set_histones(on != 0); }
EMSCRIPTEN_KEEPALIVE void st_set_ssao(int q) { g_app->set_ssao(q); }
EMSCRIPTEN_KEEPALIVE const char* st_set_view(const char* focus, double s, double o) { return hand(g_app->set_view(focus, s, o)); }
EMSCRIPTEN_KEEPALIVE const char* st_state() { return hand(g_app->state_json()); }
EMSCRIPTEN_KEEPALIVE const char* st_static() { return hand(g_app->static_json()); }
EMSCRIPTEN_KEEPALIVE const char* st_cytobands(const char* chrom) { return hand(g_app->cytobands_json(chrom)); }

// An image (RGBA, top row first) for the page: its pixels, width and height.
EMSCRIPTEN_KEEPALIVE const uint8_t* st_screenshot(int w, int h) { return g_app->screenshot(w, h).rgba.data(); }
EMSCRIPTEN_KEEPALIVE const uint8_t* st_read_canvas() { return g_app->read_canvas().rgba.data(); }
EMSCRIPTEN_KEEPALIVE int st_image_width() { return g_app->last_image().width; }
EMSCRIPTEN_KEEPALIVE int st_image_height() { return g_app->last_image().height; }

EMSCRIPTEN_KEEPALIVE const char* st_script_load(const char* text, const char* name) { return hand(g_app->script_load(text, name)); }
EMSCRIPTEN_KEEPALIVE int st_script_size() { return g_app->script_size(); }
EMSCRIPTEN_KEEPALIVE const char* st_script_run(int i) { return hand(g_app->script_run(i)); }
EMSCRIPTEN_KEEPALIVE int st_idle() { return g_app->idle() ? 1 : 0; }

}  // extern "C"

int main() {
    std::puts("ScaleTrotter module ready");
    return 0;
}
