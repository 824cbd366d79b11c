// The viewer's state and its parts: the loop and the rendering policy
// (viewer.cpp), the ImGui panels (panels.cpp). Internal to apps/viewer.
#pragma once

#include <array>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assets.hpp"
#include "core/app/camera_path.hpp"
#include "core/app/describe.hpp"
#include "core/app/genes.hpp"
#include "core/app/hover.hpp"
#include "core/app/input.hpp"
#include "core/app/motion.hpp"
#include "core/app/navigator.hpp"
#include "core/app/script.hpp"
#include "core/frame/build_frame.hpp"
#include "core/query/index_cache.hpp"
#include "core/query/picks.hpp"
#include "loader.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "viewer.hpp"

struct GLFWwindow;

namespace st::viewer {

using Clock = std::chrono::steady_clock;

// While the camera moves frames follow app::MotionQuality (core/app/motion.hpp).
// The budget of a whole turn of the frame loop: coarser above 1.2 times it
// (60 ms, 16.7 frames per second), so that every level keeps 15 or more.
inline constexpr double kMotionBudgetMs = 50;
inline constexpr double kScriptIdleTimeout_s = 300;  // a wait-idle that never ends fails the script
inline constexpr double kDefaultRadiusNm = 300;       // the neighbours tool's radius at start
inline constexpr double kMaxRadiusNm = 3000;          // its slider's end
inline constexpr int kMapBins = 64;                   // the distance map's bins along a chromosome copy (about)

// What a click in the view does (the Tools panel).
enum class Tool { Navigate, Measure, Neighbours };

class Viewer {
public:
    explicit Viewer(const ViewerOptions& o);
    ~Viewer();
    int run();

    // Window callbacks (viewer.cpp).
    void on_cursor(double x, double y);
    void on_button(int button, int action, int mods);
    void on_scroll(double dx, double dy);
    void on_key(int key, int scancode, int action, int mods);
    void on_drop(int count, const char** paths);

private:
    // viewer.cpp
    bool open_window();
    void frame_loop();
    void apply_loaded();
    void render_view(bool full);
    void update_hover();
    void rehighlight();
    void note_recomposite();  // a frame record for a recomposite (the viewer's frame times)
    frame::PickResult pick_at(double x, double y);
    void handle(const app::AppAction& a);
    void open_file(const std::string& path);
    std::string screenshot(const std::string& path, int w, int h);
    void add_keyframe();
    bool moving() const;
    bool idle() const;
    void step_script();
    app::ViewState view_state() const;
    void set_error(const std::string& e);
    void do_search(const std::string& text);
    // The tools (viewer.cpp): a click in Measure or Neighbours mode.
    void tool_click(const frame::PickResult& hit);
    void find_neighbours();
    void clear_neighbours();
    // The Track panel (viewer.cpp): a new track, its colour map, its clip percentiles.
    void open_track(const std::string& path);
    void set_colour_map(const std::string& name);
    void set_track_range(double lo, double hi);
    // The distance-map panel (viewer.cpp): the map of the focus copy, a hovered cell, a marked row.
    void update_map();
    void hover_map_cell(int i, int j);
    void mark_map_row(const frame::PickResult& hit);
    void refresh_highlights();  // --highlight, the neighbours, the hovered map cell: into the overlay
    // panels.cpp
    void draw_panels();
    void panel_journey();
    void panel_focus();
    void panel_parameters();
    void panel_display();
    void draw_menu();
    void draw_tooltip();
    void draw_overlay();
    void draw_blank();
    void draw_loading();
    void draw_help();
    void draw_ideogram();
    void panel_tools();
    void draw_tool_marks();
    void panel_track();
    void panel_map();

    ViewerOptions opt_;
    GLFWwindow* win_ = nullptr;
    int fb_w_ = 0, fb_h_ = 0, win_w_ = 0, win_h_ = 0;
    std::unique_ptr<render::CurrentContext> ctx_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<cli::SceneAssets> assets_;
    std::unique_ptr<frame::FrameCache> cache_;
    std::unique_ptr<Genome> genome_;
    std::string genome_name_;
    std::optional<app::Navigator> nav_;
    std::optional<app::InputMapper> input_;
    GenomeLoader loader_;
    std::unique_ptr<cli::ViewExtras> extras_;  // --track, --genes, --highlight
    const app::GeneTable* genes_ = &app::GeneTable::builtin();
    const app::Cytobands& bands_ = app::Cytobands::builtin();
    scale::ScaleParams params_;

    frame::Frame frame_;
    std::string blank_;   // the level in view cannot be drawn: why (shown in the window)
    bool caption_ = true;  // screenshots say when they show generated detail
    bool have_frame_ = false, frame_full_ = false, dirty_ = true;
    double frame_ms_ = 0, build_ms_ = 0;
    app::MotionQuality motion_{kMotionBudgetMs};
    uint64_t spheres_ = 0;
    std::deque<double> frame_times_;  // ms, the last frames drawn
    Clock::time_point last_input_ = Clock::now(), last_tick_ = Clock::now();
    Clock::time_point released_at_{};  // of the last button let go (== last_input_: nothing since)
    double cursor_x_ = -1, cursor_y_ = -1;
    app::Hover hover_;  // what is under the cursor: the tooltip and the highlight's target

    // UI state
    std::string error_;
    std::string status_;
    std::string search_text_;
    std::string search_hint_;
    std::string open_path_;
    std::string preset_path_ = "scaletrotter-params.json";
    std::string shot_path_;
    int shot_w_ = 1920, shot_h_ = 1080;
    std::string keyframe_path_ = "scaletrotter-path.json";
    std::vector<app::PathKey> keyframes_;
    bool show_help_ = false, show_overlay_ = true, show_panels_ = true;
    bool slider_active_ = false;
    bool expand_panels_ = false;  // the script's show-panels: open the panel window once

    // Tools
    Tool tool_ = Tool::Navigate;
    std::optional<query::PickedElement> measure_first_;   // the first click, waiting for the second
    std::optional<query::Measurement> measurement_;
    double radius_nm_ = kDefaultRadiusNm;
    std::optional<query::PickedElement> neighbour_pick_;
    std::optional<query::Point3> neighbour_centre_;
    std::vector<query::NeighbourRow> neighbour_rows_;
    int64_t neighbour_count_ = -1;  // elements found, -1: none asked for
    query::IndexCache indices_;  // per level, built on first use off this thread (after genome_: destroyed first)
    std::vector<frame::HighlightRegion> user_highlights_;  // --highlight: kept under the tool's
    std::vector<frame::HighlightRegion> neighbour_highlights_;
    std::optional<query::CopyMap> map_;  // of the focus copy, when the panel has been opened
    uint32_t map_chromosome_ = 0xFFFFFFFFu;
    float map_max_nm_ = 0;
    int map_hover_[2] = {-1, -1};
    int map_row_ = -1;

    std::string track_path_;  // the Track panel's path field

    // Script replay
    std::vector<app::ScriptStep> script_;
    size_t script_at_ = 0;
    bool scripted_ = false, script_failed_ = false, quit_ = false;
    const bool profile_ = std::getenv("ST_RENDER_PROFILE") != nullptr;  // log each frame's passes, as render does
    Clock::time_point wait_until_{};
    Clock::time_point idle_wait_since_{};
    bool waiting_idle_ = false;
    int drag_left_ = 0;  // drag steps still to move
    app::ScriptStep drag_;
    std::vector<double> scale_history_;
    struct FrameRecord {
        double at_s, ms, since_input_s;  // when it ended (since the start), how long it took, how long after the last input it ended
        bool full;    // full quality (SSAO, every sphere, the window's size)
        bool motion;  // drawn while the camera moved (full too where MotionQuality::full_quality)
        bool recomposite;  // the last frame shaded again (a new highlight)
        int width, height;
    };
    std::vector<FrameRecord> frames_;  // since the last mark
    Clock::time_point started_ = Clock::now();
    double rss_marked_mb_ = 0;
};

}  // namespace st::viewer
