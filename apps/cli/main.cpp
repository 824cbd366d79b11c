// scaletrotter: entry point. Exit status 0 on success, 1 on bad input, 2 on
// wrong usage.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "query_commands.hpp"
#include "render_commands.hpp"
#include "core/io/error.hpp"
#ifdef ST_HAVE_VIEWER
#include "viewer.hpp"
#endif

int main(int argc, char** argv) {
    auto log = spdlog::stderr_color_mt("scaletrotter");
    log->set_pattern("%^%l%$: %v");
    spdlog::set_default_logger(log);

    CLI::App app{"ScaleTrotter: travel through the human genome, from the nucleus to the atoms"};
    app.require_subcommand(1);
    st::cli::Action action;
    st::cli::add_generate(app, action);
    st::cli::add_info(app, action);
    st::cli::add_convert(app, action);
    st::cli::add_plan(app, action);
    st::cli::add_frame(app, action);
    st::cli::add_render(app, action);
    st::cli::add_tour(app, action);
    st::cli::add_query(app, action);
#ifdef ST_HAVE_VIEWER
    st::viewer::add_view(app, action);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        return action ? action() : 0;
    } catch (const st::io::InputError& e) {
        spdlog::error("{}", e.what());
        return 1;
    } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return 1;
    }
}
