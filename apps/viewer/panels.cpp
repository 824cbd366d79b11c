// The viewer's ImGui panels: journey (level, scale, offset), focus (search
// with completion, the chromosome copies, the ideogram), parameters (made
// from the one parameter table, with resets and presets), display, the
// menu, the hover tooltip, the frame-time overlay, loading and help.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/app/search.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/files.hpp"
#include "core/io/formats.hpp"
#include "core/plot/colour_map.hpp"
#include "core/scale/semantic.hpp"
#include "viewer_impl.hpp"

namespace st::viewer {
namespace {

constexpr float kPanelWidth = 330;
constexpr float kPanelMargin = 8;       // between the panels and the window's edges, pixels
constexpr float kPanelMinHeight = 120;  // pixels
constexpr size_t kCompletions = 8;
constexpr float kRowsHeight = 160;  // the neighbours list, pixels
constexpr float kMarkRadius = 5;     // the measure tool's end points, pixels
constexpr float kLegendHeight = 14;  // the colour bar, pixels
constexpr int kMapLegendSteps = 64;  // colours sampled along the map's colour bar
const ImU32 kMeasureColour = IM_COL32(230, 20, 120, 255);
const ImVec4 kErrorColour{0.75f, 0.1f, 0.1f, 1};
const ImVec4 kGeneratedColour{0.85f, 0.55f, 0.05f, 1};  // amber: not measured

ImU32 rgb(const frame::Rgb& c) { return ImGui::ColorConvertFloat4ToU32({c.r, c.g, c.b, 1}); }

// A colour bar across the panel: the colours left to right, then the
// labels of its two ends under it.
void colour_bar(const std::vector<ImU32>& colours, const std::string& lo, const std::string& hi) {
    const float w = ImGui::GetContentRegionAvail().x;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float step = w / static_cast<float>(std::max<size_t>(1, colours.size()));
    for (size_t k = 0; k < colours.size(); ++k) {
        const float x0 = p.x + step * static_cast<float>(k);
        dl->AddRectFilled({x0, p.y}, {x0 + step + 0.5f, p.y + kLegendHeight}, colours[k]);
    }
    dl->AddRect(p, {p.x + w, p.y + kLegendHeight}, ImGui::GetColorU32(ImGuiCol_Border));
    ImGui::Dummy({w, kLegendHeight});
    if (lo.empty() && hi.empty()) return;
    ImGui::TextUnformatted(lo.c_str());
    ImGui::SameLine(std::max(0.f, w - ImGui::CalcTextSize(hi.c_str()).x));
    ImGui::TextUnformatted(hi.c_str());
}

}  // namespace

void Viewer::draw_panels() {
    draw_menu();
    if (!genome_) {
        draw_loading();
        draw_help();
        return;
    }
    if (show_panels_) {
        // The panels take the window's height (they scroll inside), and never
        // more than it when the window shrinks.
        const ImGuiViewport* vp = ImGui::GetMainViewport();
        const float top = vp->WorkPos.y, room = std::max(kPanelMinHeight, vp->WorkSize.y - 2 * kPanelMargin);
        ImGui::SetNextWindowPos({vp->WorkPos.x + kPanelMargin, top + kPanelMargin}, ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize({kPanelWidth, room}, ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSizeConstraints({kPanelMinHeight, kPanelMinHeight}, {vp->WorkSize.x, room});
        ImGui::SetNextWindowCollapsed(scripted_, ImGuiCond_FirstUseEver);  // scripts click into the picture
        if (expand_panels_) ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always), expand_panels_ = false;
        if (ImGui::Begin("ScaleTrotter")) {
            if (ImGui::CollapsingHeader("Journey", ImGuiTreeNodeFlags_DefaultOpen)) panel_journey();
            if (ImGui::CollapsingHeader("Focus", ImGuiTreeNodeFlags_DefaultOpen)) panel_focus();
            if (ImGui::CollapsingHeader("Tools", ImGuiTreeNodeFlags_DefaultOpen)) panel_tools();
            if (ImGui::CollapsingHeader("Track", extras_->overlay.track ? ImGuiTreeNodeFlags_DefaultOpen : 0)) panel_track();
            if (ImGui::CollapsingHeader("Distance map", map_ ? ImGuiTreeNodeFlags_DefaultOpen : 0)) panel_map();
            else if (map_hover_[0] >= 0) hover_map_cell(-1, -1);
            if (ImGui::CollapsingHeader("Parameters")) panel_parameters();
            if (ImGui::CollapsingHeader("Display")) panel_display();
        }
        ImGui::End();
    }
    if (loader_.busy()) draw_loading();
    draw_tool_marks();
    draw_tooltip();
    draw_overlay();
    draw_blank();
    draw_help();
}

// A level with no data says so in the middle of the window, not a blank screen.
void Viewer::draw_blank() {
    if (blank_.empty() || loader_.busy()) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos({vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f}, ImGuiCond_Always, {0.5f, 0.5f});
    ImGui::SetNextWindowBgAlpha(0.85f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##blank", nullptr, flags)) ImGui::TextUnformatted(blank_.c_str());
    ImGui::End();
}

void Viewer::draw_menu() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        ImGui::TextUnformatted(("Open a genome (" + io::format_list() + ") - or drop it on the window").c_str());
        ImGui::SetNextItemWidth(320);
        const bool enter = ImGui::InputText("##open", &open_path_, ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::SameLine();
        if ((ImGui::Button("Open") || enter) && !open_path_.empty()) open_file(open_path_);
        ImGui::Separator();
        if (ImGui::MenuItem("Screenshot", "P")) handle({app::AppAction::Kind::Screenshot});
        ImGui::SetNextItemWidth(200);
        ImGui::InputText("file (empty: timestamped)", &shot_path_);
        ImGui::SetNextItemWidth(90);
        ImGui::InputInt("width", &shot_w_, 0);
        ImGui::SetNextItemWidth(90);
        ImGui::InputInt("height", &shot_h_, 0);
        shot_w_ = std::clamp(shot_w_, 16, 8192);
        shot_h_ = std::clamp(shot_h_, 16, 8192);
        if (ImGui::MenuItem("Screenshot at this size"))
            status_ = screenshot(shot_path_.empty() ? "scaletrotter-shot.png" : shot_path_, shot_w_, shot_h_);
        ImGui::Separator();
        if (ImGui::MenuItem("Add camera keyframe", "K")) add_keyframe();
        ImGui::SetNextItemWidth(200);
        ImGui::InputText("path file", &keyframe_path_);
        if (ImGui::MenuItem("Save keyframes", nullptr, false, !keyframes_.empty())) {
            try {
                io::AtomicFile f(keyframe_path_);
                const std::string text = app::path_to_json(keyframes_);
                f.write(text.data(), text.size());
                f.commit();
                status_ = fmt::format("wrote {} keyframes to {} (scaletrotter tour --path {} renders them)", keyframes_.size(), keyframe_path_,
                                      keyframe_path_);
            } catch (const std::exception& e) {
                set_error(e.what());
            }
        }
        if (ImGui::MenuItem("Clear keyframes", nullptr, false, !keyframes_.empty())) keyframes_.clear();
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Esc")) quit_ = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Panels", nullptr, &show_panels_);
        ImGui::MenuItem("Frame time", nullptr, &show_overlay_);
        if (ImGui::MenuItem("Home: the whole nucleus", "Home") && nav_) nav_->home();
        ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Help (F1)")) show_help_ = !show_help_;
    if (!frame_.generated.empty()) {
        // The status bar says, for as long as it is in view, that the detail is generated.
        ImGui::TextColored(kGeneratedColour, "generated detail");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", frame_.generated.c_str());
    }
    if (!error_.empty()) {
        ImGui::TextColored(kErrorColour, "%s", error_.c_str());
        if (ImGui::SmallButton("x")) error_.clear();
    } else if (!status_.empty()) {
        ImGui::TextDisabled("%s", status_.c_str());
    }
    ImGui::EndMainMenuBar();
}

void Viewer::panel_journey() {
    const double s = std::clamp(nav_->scale() + nav_->offset(), 0.0, 7.0);
    const auto level = static_cast<scale::Semantic>(std::min(static_cast<int>(s), scale::kSemanticCount - 1));
    ImGui::Text("%s", std::string(scale::info(level).name).c_str());
    if (s - std::floor(s) > 1e-3 && level != scale::Semantic::Atoms)
        ImGui::SameLine(), ImGui::TextDisabled("-> %s", std::string(scale::info(static_cast<scale::Semantic>(static_cast<int>(level) + 1)).name).c_str());
    float v = static_cast<float>(nav_->scale());
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderFloat("##scale", &v, 0, 7, "scale %.2f")) {
        nav_->set_scale(v);
        dirty_ = true;
    }
    slider_active_ = ImGui::IsItemActive();
    if (slider_active_) last_input_ = Clock::now();
    // The level names as ticks: a click flies there.
    for (int k = 0; k < scale::kSemanticCount; ++k) {
        if (k) ImGui::SameLine(0, 2);
        const bool here = static_cast<int>(level) == k;
        if (here) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::SmallButton(fmt::format("{}##lvl", k).c_str())) nav_->go_to_scale(k);
        if (here) ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(scale::info(static_cast<scale::Semantic>(k)).name).c_str());
    }
    float off = static_cast<float>(nav_->offset());
    ImGui::SetNextItemWidth(-60);
    if (ImGui::SliderFloat("offset", &off, -3, 3, "%.2f")) {
        nav_->set_offset(off);
        dirty_ = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("scale offset: the representation of another level at the same size on screen");
    if (ImGui::Button("Home")) nav_->home();
    ImGui::SameLine();
    ImGui::TextDisabled("orbit %.0f / %.0f deg", nav_->azimuth_deg(), nav_->elevation_deg());
}

void Viewer::panel_focus() {
    const auto spec = nav_->focus_spec(*genome_);
    const plan::Focus& f = nav_->focus();
    const std::string where = app::copy_label(*genome_, f.chromosome) + "  " +
                              app::range_label(spec.chromosome, {static_cast<uint32_t>(std::max<int64_t>(spec.bp, 0)),
                                                                 static_cast<uint32_t>(std::max<int64_t>(spec.bp, 0))});
    ImGui::TextWrapped("%s", where.c_str());
    const std::string band = bands_.band_at(spec.chromosome, static_cast<uint32_t>(std::max<int64_t>(spec.bp, 0)));
    if (!band.empty()) ImGui::SameLine(), ImGui::TextDisabled("(%s)", band.c_str());
    ImGui::SetNextItemWidth(-1);
    const bool enter = ImGui::InputTextWithHint("##search", "chr7:55,000,000 or TP53", &search_text_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter) do_search(search_text_);
    if (!search_text_.empty() && search_text_.find(':') == std::string::npos && ImGui::IsItemActive()) {
        // Completion: the gene symbols starting with what was typed, most cited first.
        for (const app::Gene* g : genes_->complete(search_text_, kCompletions)) {
            if (ImGui::Selectable(fmt::format("{}  {}  {}", g->symbol, g->chrom, g->description).c_str())) {
                search_text_ = g->symbol;
                do_search(g->symbol);
            }
        }
    }
    if (!search_hint_.empty()) ImGui::TextColored(kErrorColour, "%s", search_hint_.c_str());
    draw_ideogram();
    if (ImGui::TreeNode("Chromosome copies")) {
        const auto& pal = frame_.theme.palette;
        for (uint32_t c = 0; c < genome_->chromosomes.size(); ++c) {
            const size_t pi = 2 * static_cast<size_t>(c);
            if (pi < pal.size()) {
                const ImVec2 p = ImGui::GetCursorScreenPos();
                const float h = ImGui::GetTextLineHeight();
                ImGui::GetWindowDrawList()->AddRectFilled(p, {p.x + h, p.y + h}, rgb(pal[pi]));
                ImGui::Dummy({h, h});
                ImGui::SameLine();
            }
            if (ImGui::Selectable(fmt::format("{}##copy{}", app::copy_label(*genome_, c), c).c_str(), c == f.chromosome)) {
                const auto& ch = genome_->chromosomes[c];
                nav_->focus_on(*genome_, {ch.name, ch.copy_index, -1}, params_);
                dirty_ = true;
            }
        }
        ImGui::TreePop();
    }
}

void Viewer::draw_ideogram() {
    const auto& ch = genome_->chromosomes[nav_->focus().chromosome];
    const auto& b = bands_.of(ch.name);
    const float w = ImGui::GetContentRegionAvail().x, h = 18;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const double len = std::max<double>(1, ch.length);
    if (b.empty()) {
        dl->AddRectFilled(p, {p.x + w, p.y + h}, ImGui::GetColorU32(ImGuiCol_FrameBg));
    } else {
        for (const auto& band : b) {
            if (band.start >= ch.length) break;
            const float x0 = p.x + static_cast<float>(band.start / len) * w;
            const float x1 = p.x + static_cast<float>(std::min<double>(band.end, len) / len) * w;
            const float g = app::Cytobands::shade(band.stain);
            const float inset = band.stain == "acen" ? 4.f : 0.f;
            dl->AddRectFilled({x0, p.y + inset}, {std::max(x1, x0 + 1), p.y + h - inset},
                              ImGui::ColorConvertFloat4ToU32({g, g, g, 1}));
        }
    }
    dl->AddRect(p, {p.x + w, p.y + h}, ImGui::GetColorU32(ImGuiCol_Border));
    const auto spec = nav_->focus_spec(*genome_);
    const float mx = p.x + static_cast<float>(static_cast<double>(std::max<int64_t>(spec.bp, 0)) / len) * w;
    dl->AddTriangleFilled({mx - 5, p.y - 2}, {mx + 5, p.y - 2}, {mx, p.y + 6}, IM_COL32(200, 30, 30, 255));
    dl->AddLine({mx, p.y}, {mx, p.y + h}, IM_COL32(200, 30, 30, 255), 2);
    ImGui::InvisibleButton("##ideogram", {w, h});
    if (ImGui::IsItemHovered()) {
        const double u = std::clamp((ImGui::GetIO().MousePos.x - p.x) / w, 0.0f, 1.0f);
        const auto bp = static_cast<uint32_t>(u * (len - 1));
        const std::string at = bands_.band_at(ch.name, bp);
        ImGui::SetTooltip("%s:%s %s (click to go there)", ch.name.c_str(), app::with_commas(bp + 1ull).c_str(), at.c_str());
        if (ImGui::IsItemClicked()) {
            nav_->focus_on(*genome_, {ch.name, ch.copy_index, bp}, params_);
            dirty_ = true;
        }
    }
}

void Viewer::panel_parameters() {
    static const scale::ScaleParams defaults;
    for (const auto& spec : scale::param_specs()) {
        double& v = params_.*(spec.field);
        ImGui::PushID(spec.name);
        ImGui::SetNextItemWidth(150);
        if (ImGui::SliderScalar(spec.name, ImGuiDataType_Double, &v, &spec.min, &spec.max, "%.3g")) {
            // The phases keep their order: a begin dragged past its end moves the end.
            if (scale::check(params_).empty()) dirty_ = true;
            else v = std::clamp(v, spec.min, spec.max), dirty_ = scale::check(params_).empty();
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (--%s, %g to %g)", spec.help, scale::option_name(spec).c_str(), spec.min, spec.max);
        if (v != defaults.*(spec.field)) {
            ImGui::SameLine();
            if (ImGui::SmallButton("reset")) {
                v = defaults.*(spec.field);
                dirty_ = true;
            }
        }
        ImGui::PopID();
    }
    if (!scale::check(params_).empty()) ImGui::TextColored(kErrorColour, "%s", scale::check(params_).c_str());
    ImGui::Separator();
    for (const auto& name : scale::builtin_preset_names()) {
        if (ImGui::Button(name.c_str())) {
            params_ = scale::builtin_preset(name);
            dirty_ = true;
            status_ = "parameters: " + name;
        }
        ImGui::SameLine();
    }
    if (ImGui::Button("defaults")) {
        params_ = {};
        dirty_ = true;
    }
    ImGui::SetNextItemWidth(180);
    ImGui::InputText("##preset", &preset_path_);
    ImGui::SameLine();
    if (ImGui::Button("Save")) {
        try {
            io::AtomicFile f(preset_path_);
            const std::string text = scale::params_to_json(params_);
            f.write(text.data(), text.size());
            f.commit();
            status_ = "wrote " + preset_path_ + " (render and tour read it with --params)";
        } catch (const std::exception& e) {
            set_error(e.what());
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Load")) {
        try {
            params_ = scale::params_from_json(io::read_file(preset_path_), preset_path_);
            dirty_ = true;
        } catch (const std::exception& e) {
            set_error(e.what());
        }
    }
    if (dirty_) last_input_ = Clock::now();
}

void Viewer::panel_display() {
    bool histones = params_.histones > 0.5;
    if (ImGui::Checkbox("histones", &histones)) {
        params_.histones = histones ? 1 : 0;
        dirty_ = true;
    }
    int samples = static_cast<int>(params_.ssao_samples);
    ImGui::TextUnformatted("SSAO quality");
    for (int q : {8, 16, 32}) {
        ImGui::SameLine();
        if (ImGui::RadioButton(fmt::format("{}", q).c_str(), samples == q)) {
            params_.ssao_samples = q;
            dirty_ = true;
        }
    }
    ImGui::Checkbox("faster while moving (lower resolution, no SSAO)", &opt_.adapt);
    ImGui::Checkbox("frame time", &show_overlay_);
}

// The mode of a click in the view, the measurement, the neighbours list.
void Viewer::panel_tools() {
    int mode = static_cast<int>(tool_);
    ImGui::RadioButton("Navigate", &mode, static_cast<int>(Tool::Navigate));
    ImGui::SameLine();
    ImGui::RadioButton("Measure", &mode, static_cast<int>(Tool::Measure));
    ImGui::SameLine();
    ImGui::RadioButton("Neighbours", &mode, static_cast<int>(Tool::Neighbours));
    tool_ = static_cast<Tool>(mode);
    if (tool_ == Tool::Navigate) ImGui::TextDisabled("a click makes an element the focus");
    if (tool_ == Tool::Measure) {
        if (measurement_) {
            ImGui::TextWrapped("%s", query::measurement_label(*genome_, *measurement_).c_str());
            ImGui::TextDisabled("centre to centre; a click starts again");
        } else {
            ImGui::TextDisabled(measure_first_ ? "click a second element" : "click two elements");
        }
    }
    if (tool_ == Tool::Neighbours || neighbour_count_ >= 0) {
        float r = static_cast<float>(radius_nm_);
        ImGui::SetNextItemWidth(-60);
        if (ImGui::SliderFloat("radius", &r, 10, static_cast<float>(kMaxRadiusNm), "%.0f nm", ImGuiSliderFlags_Logarithmic)) radius_nm_ = r;
        if (ImGui::IsItemDeactivatedAfterEdit()) find_neighbours();  // on release: a query per drag, not per frame
        if (neighbour_count_ < 0) ImGui::TextDisabled("click an element: everything within the radius at its level lights up");
    }
    if (neighbour_count_ >= 0) {
        ImGui::Text("%lld elements in %zu runs", static_cast<long long>(neighbour_count_), neighbour_rows_.size());
        ImGui::SameLine();
        if (ImGui::SmallButton("clear")) {
            neighbour_pick_.reset();
            clear_neighbours();
        }
        if (ImGui::BeginTable("##neighbours", 4, ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV,
                              {0, kRowsHeight})) {
            ImGui::TableSetupScrollFreeze(0, 1);
            ImGui::TableSetupColumn("copy", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("range", ImGuiTableColumnFlags_WidthStretch, 3);
            ImGui::TableSetupColumn("nm", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("genes", ImGuiTableColumnFlags_WidthStretch, 1);
            ImGui::TableHeadersRow();
            for (size_t i = 0; i < neighbour_rows_.size(); ++i) {
                const auto& row = neighbour_rows_[i];
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                if (ImGui::Selectable(fmt::format("{}##n{}", row.copy, i).c_str(), false, ImGuiSelectableFlags_SpanAllColumns)) {
                    nav_->focus_on(*genome_, row.focus, params_);  // fly to the run's nearest element
                    dirty_ = true;
                }
                if (ImGui::IsItemHovered())
                    ImGui::SetTooltip("%s (%s), %.0f nm\n%s\nclick: fly there", row.range.c_str(), row.copy.c_str(), row.distance_nm, row.genes.c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(row.range.c_str());
                ImGui::TableNextColumn();
                ImGui::Text("%.0f", row.distance_nm);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(row.genes.c_str());
            }
            ImGui::EndTable();
        }
    }
}

// The track shown, its colour bar (the overlay's sampled map as
// rectangles, the values at its ends), the colour map and the clip
// percentiles; a path field opens another track.
void Viewer::panel_track() {
    frame::Overlay& o = extras_->overlay;
    if (!o.track) ImGui::TextDisabled("no track (--track FILE, or open one below)");
    else if (frame_.track) ImGui::TextWrapped("%s (%s): %zu of %zu elements covered", frame_.track->name.c_str(),
                                              std::string(level_name(frame_.track->level)).c_str(), frame_.track->covered, frame_.track->elements);
    else ImGui::TextWrapped("%s: not shown at this level", o.track->name.c_str());
    if (o.track && !o.map.empty() && !(frame_.track && frame_.track->colours)) {
        std::vector<ImU32> colours;
        for (const auto& c : o.map) colours.push_back(rgb(c));
        if (frame_.track) colour_bar(colours, fmt::format("{:.3g}", frame_.track->lo), fmt::format("{:.3g} {}", frame_.track->hi, frame_.track->unit));
        else colour_bar(colours, "", "");
    } else if (frame_.track && frame_.track->colours) {
        ImGui::TextDisabled("a colour track: drawn in its own colours");
    }
    ImGui::SetNextItemWidth(150);
    if (ImGui::BeginCombo("colour map", o.colour_map.c_str())) {
        for (const auto& name : plot::colour_map_names())
            if (ImGui::Selectable(name.c_str(), name == o.colour_map)) set_colour_map(name);
        ImGui::EndCombo();
    }
    if (!o.scale.absolute) {
        float lo = static_cast<float>(o.scale.lo), hi = static_cast<float>(o.scale.hi);
        ImGui::SetNextItemWidth(150);
        if (ImGui::DragFloatRange2("clip percentiles", &lo, &hi, 0.2f, 0, 100, "%.1f", "%.1f", ImGuiSliderFlags_AlwaysClamp) && lo < hi)
            set_track_range(lo, hi);
    } else {
        ImGui::TextDisabled("values %.3g to %.3g (--track-values)", o.scale.lo, o.scale.hi);
    }
    ImGui::SetNextItemWidth(-60);
    const bool enter = ImGui::InputTextWithHint("##track", "a BED, bedGraph or bigWig file, or cpg", &track_path_,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open##track") || enter) && !track_path_.empty()) open_track(track_path_);
}

// The distance map of the focus copy as coloured cells (near: bright);
// the cursor on a cell lights up both bins in the view, the row a click in
// the view marked is outlined.
void Viewer::panel_map() {
    update_map();
    if (!map_) return;
    const query::CopyMap& m = *map_;
    ImGui::TextWrapped("%s, %s bins, up to %.0f nm", app::copy_label(*genome_, m.region.chromosome).c_str(),
                       app::distance_label(m.resolution_bp).c_str(), map_max_nm_);
    const float side = ImGui::GetContentRegionAvail().x, cell = side / static_cast<float>(m.n);
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const plot::ColourMap& cmap = plot::colour_map(plot::kDefaultColourMap);
    for (int i = 0; i < m.n; ++i)
        for (int j = 0; j < m.n; ++j) {
            const float d = m.distance_nm[static_cast<size_t>(i) * m.n + j];
            ImU32 col = IM_COL32(200, 200, 200, 255);  // an empty bin
            if (std::isfinite(d)) {
                const plot::Rgb8 c = cmap.at(1.0 - (map_max_nm_ > 0 ? d / map_max_nm_ : 0));
                col = IM_COL32(c.r, c.g, c.b, 255);
            }
            const ImVec2 a{p.x + cell * static_cast<float>(j), p.y + cell * static_cast<float>(i)};
            dl->AddRectFilled(a, {a.x + cell + 0.5f, a.y + cell + 0.5f}, col);
        }
    if (map_row_ >= 0) {
        const float y = p.y + cell * static_cast<float>(map_row_);
        dl->AddRect({p.x, y}, {p.x + side, y + cell}, kMeasureColour, 0, 0, 2);
    }
    ImGui::InvisibleButton("##map", {side, side});
    if (ImGui::IsItemHovered()) {
        const ImVec2 q = ImGui::GetIO().MousePos;
        const int i = std::clamp(static_cast<int>((q.y - p.y) / cell), 0, m.n - 1), j = std::clamp(static_cast<int>((q.x - p.x) / cell), 0, m.n - 1);
        hover_map_cell(i, j);
        const float d = m.distance_nm[static_cast<size_t>(i) * m.n + j];
        const auto a = query::map_bin_highlight(*genome_, m, i), b = query::map_bin_highlight(*genome_, m, j);
        ImGui::SetTooltip("%s\n%s\n%s", app::range_label(a.chromosome, {a.begin, a.end}).c_str(),
                          app::range_label(b.chromosome, {b.begin, b.end}).c_str(),
                          std::isfinite(d) ? fmt::format("{:.0f} nm", d).c_str() : "an empty bin");
    } else if (map_hover_[0] >= 0 && !scripted_) {
        hover_map_cell(-1, -1);
    }
    // The legend: distance in nm from near (0, bright) to far (the map's
    // top, and beyond it the same colour); grey cells are empty bins.
    std::vector<ImU32> colours;
    for (int k = 0; k < kMapLegendSteps; ++k) {
        const plot::Rgb8 c = cmap.at(1.0 - static_cast<double>(k) / (kMapLegendSteps - 1));
        colours.push_back(IM_COL32(c.r, c.g, c.b, 255));
    }
    colour_bar(colours, "0 nm", fmt::format(">= {:.0f} nm", map_max_nm_));
    ImGui::TextDisabled("grey: a bin without data");
}

// The measurement as a line between its two points in the view (and the
// first point while the second is awaited), the neighbours' centre.
void Viewer::draw_tool_marks() {
    if (!have_frame_) return;
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    auto at = [&](query::Point3 p) { return query::project(frame_.view, p, win_w_, win_h_); };
    auto pos = [&](const query::PickedElement& e) {
        const Vec3 p = genome_->level(e.level).pos[e.element];
        return query::Point3{p.x, p.y, p.z};
    };
    if (measurement_) {
        const auto a = at(measurement_->pa), b = at(measurement_->pb);
        if (a && b) {
            const ImVec2 pa{static_cast<float>(a->x), static_cast<float>(a->y)}, pb{static_cast<float>(b->x), static_cast<float>(b->y)};
            dl->AddLine(pa, pb, kMeasureColour, 2.5f);
            dl->AddCircleFilled(pa, kMarkRadius, kMeasureColour);
            dl->AddCircleFilled(pb, kMarkRadius, kMeasureColour);
            const std::string label = fmt::format("{:.0f} nm", measurement_->distance_nm);
            const ImVec2 mid{(pa.x + pb.x) * 0.5f + 8, (pa.y + pb.y) * 0.5f - 8};
            const ImVec2 sz = ImGui::CalcTextSize(label.c_str());
            dl->AddRectFilled({mid.x - 3, mid.y - 2}, {mid.x + sz.x + 3, mid.y + sz.y + 2}, IM_COL32(255, 255, 255, 220), 3);
            dl->AddText(mid, kMeasureColour, label.c_str());
        }
    } else if (measure_first_ && tool_ == Tool::Measure) {
        if (const auto a = at(pos(*measure_first_))) dl->AddCircleFilled({static_cast<float>(a->x), static_cast<float>(a->y)}, kMarkRadius, kMeasureColour);
    }
    if (neighbour_centre_)
        if (const auto c = at(*neighbour_centre_)) dl->AddCircle({static_cast<float>(c->x), static_cast<float>(c->y)}, kMarkRadius + 2, kMeasureColour, 0, 2.5f);
}

void Viewer::draw_tooltip() {
    if (hover_.description().title.empty() || ImGui::GetIO().WantCaptureMouse || (input_ && input_->dragging())) return;
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(hover_.description().title.c_str());
    for (const auto& l : hover_.description().lines) ImGui::TextDisabled("%s", l.c_str());
    ImGui::EndTooltip();
}

void Viewer::draw_overlay() {
    if (!show_overlay_ || frame_times_.empty()) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos({vp->WorkPos.x + vp->WorkSize.x - 8, vp->WorkPos.y + vp->WorkSize.y - 8}, ImGuiCond_Always, {1, 1});
    ImGui::SetNextWindowBgAlpha(0.6f);
    const ImGuiWindowFlags fl = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    if (ImGui::Begin("##frame time", nullptr, fl)) {
        ImGui::Text("%.0f ms (frame layer %.1f ms), %s spheres, %s", frame_ms_, build_ms_, app::with_commas(spheres_).c_str(),
                    frame_full_ || motion_.full_quality() ? "full quality"
                                : fmt::format("moving: {}x{}, no SSAO", renderer_ ? renderer_->width() : 0, renderer_ ? renderer_->height() : 0).c_str());
        std::vector<float> t(frame_times_.begin(), frame_times_.end());
        ImGui::PlotLines("##times", t.data(), static_cast<int>(t.size()), 0, nullptr, 0, FLT_MAX, {260, 36});
    }
    ImGui::End();
}

void Viewer::draw_loading() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos({vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f}, ImGuiCond_Always, {0.5f, 0.5f});
    ImGui::SetNextWindowSize({420, 0});
    if (ImGui::Begin("Loading", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize)) {
        if (loader_.busy()) {
            ImGui::Text("loading %s ... %.0f s", loader_.label().c_str(), loader_.seconds());
            const float p = loader_.progress();
            // Unknown progress (reading a file): a bar that moves.
            ImGui::ProgressBar(p >= 0 ? p : static_cast<float>(std::fmod(loader_.seconds() * 0.5, 1.0)), {-1, 0},
                               p >= 0 ? nullptr : "reading");
            ImGui::TextDisabled("the built-in genome is generated once (a few seconds), then read from the cache");
        } else if (!error_.empty()) {
            ImGui::TextColored(kErrorColour, "%s", error_.c_str());
            ImGui::TextUnformatted("File > Open another genome, or drop one on the window.");
        }
    }
    ImGui::End();
}

void Viewer::draw_help() {
    if (!show_help_) return;
    ImGui::SetNextWindowSize({560, 0}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Help (F1)", &show_help_)) {
        ImGui::TextUnformatted(app::controls_help());
        ImGui::Separator();
        ImGui::TextWrapped("The levels (Table 1 of the ScaleTrotter paper): 0 nucleus, 1 chromosome, 2 chromosome with detail, 3 fibers, "
                           "4 nucleosomes, 5 nucleotides, 6 nucleotides with detail, 7 atoms. Between two levels the finer one "
                           "appears inside the coarser (visual scale embedding) or the colours change.");
        ImGui::Separator();
        ImGui::TextWrapped("Tools panel: Navigate (a click makes an element the focus), Measure (click two elements: the distance "
                           "between their centres in nm, drawn as a line, and their genomic separation when on one chromosome copy), "
                           "Neighbours (click one element: everything within the radius at its level lights up and is listed; "
                           "a row of the list flies there).");
        ImGui::TextWrapped("Distance map panel: the distances between bins of the focus chromosome copy (near: bright); the "
                           "cursor on a cell lights up both bins in the view, a click in the view outlines the row of its bin.");
        ImGui::TextWrapped("Track panel: the track shown (--track, or a file opened there) with its colour bar; choose the colour "
                           "map and the percentiles of each level's values at its ends.");
    }
    ImGui::End();
}

}  // namespace st::viewer
