#include "scene.hpp"

#include <cstdlib>
#include <spdlog/spdlog.h>

#include "core/io/directory_store.hpp"


namespace st::cli {
namespace {

constexpr const char* kLlvmpipeThreads = "2";

}  // namespace

void prefer_llvmpipe_threads() { ::setenv("LP_NUM_THREADS", kLlvmpipeThreads, 0); }

Scene::Scene(const Genome& g, const std::string& template_file, const std::string& fasta_file, int w, int h)
    : genome_(g), assets_(template_file, fasta_file), context_((prefer_llvmpipe_threads(), render::GlApi::Desktop33)), renderer_(context_, {w, h}) {
    cache_.set_store(io::cache_dir_store());  // the view sets, made once per machine
    profile_env_ = std::getenv("ST_RENDER_PROFILE") != nullptr;
    if (profile_env_) renderer_.set_profiling(true);
}

Scene::~Scene() = default;

render::FrameStats Scene::draw(const plan::RenderPlan& p, const scale::ScaleParams& params) {
    const auto t0 = std::chrono::steady_clock::now();
    frame_ = frame::build_frame(genome_, p, params, assets_.get(), {renderer_.width(), renderer_.height()}, cache_);
    build_ = std::chrono::steady_clock::now() - t0;
    auto stats = renderer_.draw(frame_);
    if (profile_env_)
        spdlog::info("passes: spheres {:.1f} ms, SSAO {:.1f} ms, composite and outline {:.1f} ms, rest {:.1f} ms",
                     stats.pass_ms[render::kPassSpheres], stats.pass_ms[render::kPassSsao],
                     stats.pass_ms[render::kPassComposite], stats.pass_ms[render::kPassOther]);
    return stats;
}

}  // namespace st::cli
