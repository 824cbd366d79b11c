// What render and tour draw with: a headless context, the renderer, the
// frame cache, and the assets (the user's template or 1AOI, the reference
// sequence). One frame = build_frame (core) + Renderer::draw.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "assets.hpp"
#include "core/frame/build_frame.hpp"
#include "core/plan/plan.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

namespace st::cli {

class Scene {
public:
    Scene(const Genome& g, const std::string& template_file, const std::string& fasta_file, int w, int h);
    ~Scene();
    // Builds the frame of a plan and draws it; the frame is kept for picking.
    render::FrameStats draw(const plan::RenderPlan& p, const scale::ScaleParams& params);
    render::Renderer& renderer() { return renderer_; }
    void set_overlay(const frame::Overlay* o) { assets_.set_overlay(o); }
    const frame::Frame& last_frame() const { return frame_; }
    // Time the frame layer took for the last frame.
    std::chrono::steady_clock::duration last_build() const { return build_; }

private:
    const Genome& genome_;
    SceneAssets assets_;
    render::HeadlessContext context_;
    render::Renderer renderer_;
    frame::FrameCache cache_;
    frame::Frame frame_;
    std::chrono::steady_clock::duration build_{};
    bool profile_env_ = false;  // ST_RENDER_PROFILE=1: print each frame's passes
};

// llvmpipe is fastest with one thread per core on these machines; set
// before the first context unless the user chose.
void prefer_llvmpipe_threads();

}  // namespace st::cli
