// plan / render / tour. Thin: options in, core and renderer calls, files out.
#include "render_commands.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>
#include <set>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/app/camera_path.hpp"
#include "core/io/directory_store.hpp"
#include "core/io/files.hpp"
#include "core/frame/caption.hpp"
#include "core/io/formats.hpp"
#include "core/synth/fill.hpp"
#include "core/io/png.hpp"
#include "core/plan/plan.hpp"
#include "core/plan/plan_json.hpp"
#include "core/synth/generator.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "core/frame/frame_json.hpp"
#ifdef ST_HAVE_RENDER
#include "render/renderer.hpp"
#include "scene.hpp"
#endif
#include "assets.hpp"
#include "core/frame/build_frame.hpp"
#include "view_options.hpp"

namespace st::cli {

void add_plan(CLI::App& app, Action& action) {
    auto* c = app.add_subcommand("plan", "print the render plan of one point of the journey (what a frame draws)");
    auto v = std::make_shared<ViewOpts>();
    auto scale_text = std::make_shared<std::string>("nucleus");
    auto json = std::make_shared<bool>(false);
    add_view_options(c, *v);
    c->add_option("--scale", *scale_text, "scale: 0..7 or a level name (nucleus, chromosome, ..., atoms)")->capture_default_str();
    c->add_flag("--json", *json, "print JSON (the default is a short summary)");
    c->callback([&action, c, v, scale_text, json] {
        resolve_params(c, *v);
        const double s = parse_scale(*scale_text);
        action = [v, s, json] {
            const Genome g = load_source(v->source);
            const auto extras = load_extras(g, *v);  // checked here too; a plan does not depend on them
            const auto p = plan::build_plan(g, s, v->offset, focus_for(g, *v), v->params);
            if (*json) {
                std::cout << plan::to_json(p, g) << "\n";
                return 0;
            }
            std::cout << fmt::format("scale {:.3f}: {} (t = {:.2f}, {}), camera {:.0f} nm from the focus on {}\n", p.scale,
                                     scale::info(p.level).name, p.t, scale::name(p.transition), p.camera.distance_nm,
                                     g.chromosomes[p.focus.chromosome].name);
            for (const auto& l : p.layers) {
                uint64_t n = 0;
                for (const auto& r : l.ranges) n += r.size();
                std::cout << fmt::format("  layer {:<18} {:>9} {:<10} opacity {:.2f} flatten {:.2f}{}\n",
                                         scale::info(l.semantic).name, n, level_name(l.instances), l.opacity, l.flatten,
                                         l.mask_layer >= 0 ? " masked" : "");
            }
            for (const auto& n : p.notes) std::cout << "  note: " << n << "\n";
            return 0;
        };
    });
}

#ifdef ST_HAVE_RENDER
// Timing of `render --repeat N`: median, minimum and maximum of N frames
// (frame layer + draw + read-back) after one warm-up, and each pass's median
// from N more frames timed pass by pass (glFinish after each).
struct RepeatTimes {
    std::vector<double> frame_ms, build_ms;
    std::vector<std::array<double, render::kPassCount>> pass_ms;
    int64_t fragments = -1, primitives = -1;  // of the last profiled frame (render::FrameStats)
};

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

RepeatTimes time_frames(Scene& scene, const plan::RenderPlan& p, const scale::ScaleParams& params, int n) {
    RepeatTimes t;
    using clock = std::chrono::steady_clock;
    auto ms = [](clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
    render::Image img;
    for (int i = 0; i < n; ++i) {
        const auto a = clock::now();
        scene.draw(p, params);
        scene.renderer().read_image(img);  // the read-back waits for the frame
        t.frame_ms.push_back(ms(clock::now() - a));
        t.build_ms.push_back(ms(scene.last_build()));
    }
    scene.renderer().set_profiling(true);
    for (int i = 0; i < n; ++i) {
        const auto stats = scene.draw(p, params);
        scene.renderer().read_image(img);
        std::array<double, render::kPassCount> row{};
        std::copy(std::begin(stats.pass_ms), std::end(stats.pass_ms), row.begin());
        t.pass_ms.push_back(row);
        t.fragments = stats.fragments;
        t.primitives = stats.primitives;
    }
    scene.renderer().set_profiling(false);
    return t;
}

// Why a point of the journey cannot be drawn, and what would help.
std::string blank_message(const Genome& g, const plan::RenderPlan& p) {
    return fmt::format("scale {:.2f} ({}) cannot be drawn: this genome's finest level is {}{}", p.scale,
                       scale::info(p.level).name, level_name(g.finest()),
                       synth::can_fill(g) ? " (generated detail is off: drop --no-generate to fill in the finer levels)" : "");
}

void print_times(const RepeatTimes& t, const plan::RenderPlan& p, int w, int h, uint64_t spheres, bool json) {
    std::array<double, render::kPassCount> pass{};
    for (int k = 0; k < render::kPassCount; ++k) {
        std::vector<double> v;
        for (const auto& f : t.pass_ms) v.push_back(f[static_cast<size_t>(k)]);
        pass[static_cast<size_t>(k)] = median(v);
    }
    double pass_sum = 0;
    for (double x : pass) pass_sum += x;
    const double med = median(t.frame_ms);
    const double lo = *std::min_element(t.frame_ms.begin(), t.frame_ms.end());
    const double hi = *std::max_element(t.frame_ms.begin(), t.frame_ms.end());
    if (json) {
        nlohmann::json j = {{"scale", p.scale}, {"level", std::string(scale::info(p.level).name)}, {"width", w}, {"height", h},
                            {"frames", t.frame_ms.size()}, {"spheres", spheres}, {"median_ms", med}, {"min_ms", lo},
                            {"max_ms", hi}, {"frame_layer_median_ms", median(t.build_ms)}, {"frame_ms", t.frame_ms}};
        for (int k = 0; k < render::kPassCount; ++k) {
            j["passes"][render::kPassNames[k]] = {{"median_ms", pass[static_cast<size_t>(k)]},
                                       {"share", pass_sum > 0 ? pass[static_cast<size_t>(k)] / pass_sum : 0}};
        }
        if (t.fragments >= 0) j["sphere_passes"] = {{"fragments", t.fragments}, {"primitives", t.primitives}};
        std::cout << j.dump(2) << "\n";
        return;
    }
    std::cout << fmt::format("{} frames of {}x{} at scale {:.2f} ({}), {} spheres: median {:.1f} ms, min {:.1f}, max {:.1f} "
                             "(frame layer {:.2f} ms)\n",
                             t.frame_ms.size(), w, h, p.scale, scale::info(p.level).name, spheres, med, lo, hi, median(t.build_ms));
    for (int k = 0; k < render::kPassCount; ++k)
        std::cout << fmt::format("  {:<10} {:7.1f} ms  {:5.1f}%\n", render::kPassNames[k], pass[static_cast<size_t>(k)],
                                 pass_sum > 0 ? 100 * pass[static_cast<size_t>(k)] / pass_sum : 0.0);
    // What the sphere passes cost in work, where the GL counts it: the
    // fragments shaded per pixel of the image (overdraw) tell a culling
    // change's effect apart from the machine's noise.
    if (t.fragments >= 0)
        std::cout << fmt::format("  sphere passes: {} fragments shaded ({:.1f} per pixel), {} primitives after clipping\n", t.fragments,
                                 static_cast<double>(t.fragments) / (static_cast<double>(w) * h), t.primitives);
}

void add_render(CLI::App& app, Action& action) {
    auto* c = app.add_subcommand("render", "render a still at any point of the journey to a PNG");
    auto v = std::make_shared<ViewOpts>();
    auto scale_text = std::make_shared<std::string>("nucleus");
    auto size = std::make_shared<std::string>("1920x1080");
    auto out = std::make_shared<std::string>();
    auto repeat = std::make_shared<int>(0);
    auto json = std::make_shared<bool>(false);
    add_view_options(c, *v);
    c->add_option("--scale", *scale_text, "scale: 0..7 or a level name")->capture_default_str();
    c->add_option("--size", *size, "image size WIDTHxHEIGHT")->capture_default_str();
    c->add_option("-o,--output", *out, "output PNG (optional with --repeat)");
    c->add_option("--repeat", *repeat, "render the frame N times after a warm-up and print the median, minimum and maximum "
                                       "frame time and each pass's share")
        ->check(CLI::Range(1, 100000));
    c->add_flag("--json", *json, "with --repeat: print the times as JSON");
    c->callback([&action, c, v, scale_text, size, out, repeat, json] {
        resolve_params(c, *v);
        if (out->empty() && *repeat == 0) throw CLI::RequiredError("--output (or --repeat N)");
        if (*json && *repeat == 0) throw CLI::ValidationError("--json", "needs --repeat N");
        const double s = parse_scale(*scale_text);
        int w = 0, h = 0;
        parse_size(*size, w, h);
        action = [v, s, w, h, out, repeat, json] {
            const Genome g = load_source(v->source);
            const auto extras = load_extras(g, *v);
            const auto p = plan::build_plan(g, s, v->offset, focus_for(g, *v), v->params);
            if (p.blank()) throw std::runtime_error(blank_message(g, p));
            Scene scene(g, v->template_file, v->fasta_file, w, h);
            scene.set_overlay(&extras->overlay);
            const auto stats = scene.draw(p, v->params);
            for (const auto& n : scene.last_frame().notes) spdlog::warn("{}", n);
            auto img = scene.renderer().read_image();
            if (v->caption) {
                burn_legend(img.rgba, img.width, img.height, scene.last_frame());
                frame::burn_caption(img.rgba, img.width, img.height, scene.last_frame().generated);
            }
            if (!out->empty()) {
                io::write_png(*out, img.width, img.height, img.rgba);
                spdlog::info("wrote {} ({}x{}, scale {:.2f} = {}, {} spheres)", *out, w, h, p.scale, scale::info(p.level).name,
                             stats.spheres);
            }
            if (*repeat > 0) print_times(time_frames(scene, p, v->params, *repeat), p, w, h, stats.spheres, *json);
            return 0;
        };
    });
}

void add_tour(CLI::App& app, Action& action) {
    auto* c = app.add_subcommand("tour", "render a smooth zoom toward the focus as a video (ffmpeg) or PNG frames");
    auto v = std::make_shared<ViewOpts>();
    auto from = std::make_shared<std::string>("nucleus");
    auto to = std::make_shared<std::string>("atoms");
    auto seconds = std::make_shared<double>(20);
    auto fps = std::make_shared<int>(30);
    auto size = std::make_shared<std::string>("1280x720");
    auto out = std::make_shared<std::string>();
    auto path = std::make_shared<std::string>();
    add_view_options(c, *v);
    auto* from_opt = c->add_option("--from", *from, "start scale: 0..7 or a level name")->capture_default_str();
    auto* to_opt = c->add_option("--to", *to, "end scale: 0..7 or a level name")->capture_default_str();
    c->add_option("--path", *path, "a camera path: JSON keyframes as the viewer saves them (key K, File > Save keyframes); "
                                   "the tour follows them instead of --from/--to/--focus")
        ->excludes(from_opt)
        ->excludes(to_opt)
        ->excludes(c->get_option("--focus"));
    c->add_option("--seconds", *seconds, "length of the video")->capture_default_str()->check(CLI::Range(0.1, 3600.0));
    c->add_option("--fps", *fps, "frames per second")->capture_default_str()->check(CLI::Range(1, 240));
    c->add_option("--size", *size, "frame size WIDTHxHEIGHT")->capture_default_str();
    c->add_option("-o,--output", *out, "output: a video (.mp4, .mkv, .webm) or a folder for PNG frames")->required();
    c->callback([&action, c, v, from, to, seconds, fps, size, out, path] {
        resolve_params(c, *v);
        const double s0 = parse_scale(*from), s1 = parse_scale(*to);
        int w = 0, h = 0;
        parse_size(*size, w, h);
        const bool video = out->size() > 4 && (out->ends_with(".mp4") || out->ends_with(".mkv") || out->ends_with(".webm"));
        if (video && (w % 2 || h % 2)) throw CLI::ValidationError("--size", "video frames need an even width and height");
        action = [=] {
            const Genome g = load_source(v->source);
            const auto extras = load_extras(g, *v);
            const plan::Focus focus = focus_for(g, *v);
            std::optional<app::CameraPath> camera_path;
            if (!path->empty()) {
                try {
                    camera_path.emplace(g, app::parse_path(io::read_file(*path), *path), v->params);
                } catch (const std::invalid_argument& e) {
                    throw std::runtime_error(fmt::format("--path: {}", e.what()));
                }
            }
            Scene scene(g, v->template_file, v->fasta_file, w, h);
            scene.set_overlay(&extras->overlay);
            render::Renderer& r = scene.renderer();
            const int frames = std::max(1, static_cast<int>(std::lround(*seconds * *fps)));
            FILE* pipe = nullptr;
            std::string tmp;
            if (video) {
                if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0)
                    throw std::runtime_error("tour: ffmpeg is not installed (apt-get install ffmpeg), or write PNG frames to a folder");
                const std::string ext = out->substr(out->rfind('.'));
                tmp = *out + ".tmp" + ext;
                const std::string cmd = fmt::format(
                    "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s {}x{} -r {} -i - -c:v libx264 -preset veryfast -pix_fmt yuv420p "
                    "-crf 20 '{}'",
                    w, h, *fps, tmp);
                pipe = ::popen(cmd.c_str(), "w");
                if (!pipe) throw std::runtime_error("tour: cannot start ffmpeg");
            } else {
                std::filesystem::create_directories(*out);
            }
            ProgressBar bar(fmt::format("rendering {} frames", frames));
            render::Image img;  // one buffer for every frame
            std::set<int> blank_said;  // levels already said to be blank
            for (int f = 0; f < frames; ++f) {
                // Constant zoom speed (scale is log-distance), eased at both ends.
                const double u = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
                const double e = u * u * (3 - 2 * u);
                const auto p = camera_path ? camera_path->plan_at(e) : plan::build_plan(g, s0 + (s1 - s0) * e, v->offset, focus, v->params);
                if (p.blank() && blank_said.insert(static_cast<int>(p.level)).second) spdlog::warn("{}", blank_message(g, p));
                scene.draw(p, v->params);
                r.read_image(img);
                if (v->caption) {
                    burn_legend(img.rgba, img.width, img.height, scene.last_frame());
                    frame::burn_caption(img.rgba, img.width, img.height, scene.last_frame().generated);
                }
                if (pipe) {
                    if (std::fwrite(img.rgba.data(), 1, img.rgba.size(), pipe) != img.rgba.size()) {
                        ::pclose(pipe);
                        std::remove(tmp.c_str());
                        throw std::runtime_error("tour: ffmpeg stopped reading frames");
                    }
                } else {
                    io::write_png(fmt::format("{}/frame_{:05d}.png", *out, f), img.width, img.height, img.rgba);
                }
                bar.update(static_cast<uint64_t>(f + 1), static_cast<uint64_t>(frames));
            }
            bar.finish();
            if (pipe) {
                if (::pclose(pipe) != 0) {
                    std::remove(tmp.c_str());
                    throw std::runtime_error("tour: ffmpeg failed");
                }
                std::filesystem::rename(tmp, *out);
            }
            if (camera_path)
                spdlog::info("wrote {} ({} frames, {}x{} at {} fps, along the {} keyframes of {})", *out, frames, w, h, *fps, camera_path->size(), *path);
            else
                spdlog::info("wrote {} ({} frames, {}x{} at {} fps, scale {:.2f} to {:.2f})", *out, frames, w, h, *fps, s0, s1);
            return 0;
        };
    });
}
#else
// A build without the renderer (-DST_RENDER=OFF): render and tour are
// there, and say so, rather than unknown.
namespace {
void add_without_renderer(CLI::App& app, Action& action, const char* name, const char* what) {
    auto* c = app.add_subcommand(name, fmt::format("{} (not in this build: configured with -DST_RENDER=OFF)", what));
    c->allow_extras();
    c->callback([&action, name] {
        action = [name]() -> int {
            throw std::runtime_error(fmt::format("{}: this build of scaletrotter has no renderer (configured with -DST_RENDER=OFF); "
                                                 "`plan` and `frame --json` show what would be drawn",
                                                 name));
        };
    });
}
}  // namespace

void add_render(CLI::App& app, Action& action) { add_without_renderer(app, action, "render", "render one point of the journey to PNG"); }
void add_tour(CLI::App& app, Action& action) { add_without_renderer(app, action, "tour", "render the journey to a video"); }
#endif

void add_frame(CLI::App& app, Action& action) {
    auto* c = app.add_subcommand("frame", "print the frame of one point of the journey: what the renderer is given (no GL)");
    auto v = std::make_shared<ViewOpts>();
    auto scale_text = std::make_shared<std::string>("nucleus");
    auto size = std::make_shared<std::string>("1280x720");
    auto json = std::make_shared<bool>(false);
    add_view_options(c, *v);
    c->add_option("--scale", *scale_text, "scale: 0..7 or a level name")->capture_default_str();
    c->add_option("--size", *size, "viewport WIDTHxHEIGHT")->capture_default_str();
    c->add_flag("--json", *json, "print JSON (the default is a short summary)");
    c->callback([&action, c, v, scale_text, size, json] {
        resolve_params(c, *v);
        const double s = parse_scale(*scale_text);
        int w = 0, h = 0;
        parse_size(*size, w, h);
        action = [v, s, w, h, json] {
            const Genome g = load_source(v->source);
            const auto extras = load_extras(g, *v);
            const auto p = plan::build_plan(g, s, v->offset, focus_for(g, *v), v->params);
            SceneAssets assets(v->template_file, v->fasta_file);
            assets.set_overlay(&extras->overlay);
            frame::FrameCache cache;
            cache.set_store(io::cache_dir_store());
            const frame::Frame f = frame::build_frame(g, p, v->params, assets.get(), {w, h}, cache);
            if (*json) {
                std::cout << frame::to_json(f, g) << "\n";
                return 0;
            }
            std::cout << fmt::format("scale {:.3f}: {}, {}x{}, {} instances in {} layers\n", p.scale, scale::info(p.level).name, w, h,
                                     f.instances(), f.layers.size());
            for (const auto& l : f.layers) {
                size_t runs = 0, nucs = 0;
                for (const auto& d : l.spheres) runs += d.runs.size();
                for (const auto& d : l.templates) nucs += d.visible.size();
                std::cout << fmt::format("  layer {:<18} {:>10} instances, {} runs, {} nucleosomes, opacity {:.2f}, masked by {}, AO 1/{}\n",
                                         scale::info(l.semantic).name, l.instances(), runs, nucs, l.opacity, l.masked_by,
                                         l.ao.divisor);
            }
            if (f.track)
                std::cout << fmt::format("  track {}: {} level, {:.4g} to {:.4g} {}({})\n", f.track->name, level_name(f.track->level), f.track->lo,
                                         f.track->hi, f.track->unit.empty() ? "" : f.track->unit + " ", f.track->colours ? "its colours" : f.track->colour_map);
            for (const auto& region : f.highlights) std::cout << "  highlight: " << region << "\n";
            for (const auto& n : f.notes) std::cout << "  note: " << n << "\n";
            return 0;
        };
    });
}

}  // namespace st::cli
