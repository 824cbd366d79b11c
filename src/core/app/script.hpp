// `scaletrotter view --script FILE`: a replay of input, one command a line
// ('#' starts a comment), run against the real window (scripts/README and
// the README list the commands):
//
//   wheel N [fine]                  N notches (negative: out), Shift with fine
//   move X Y | click X Y            the cursor, a left click (window pixels)
//   drag left|right|middle X0 Y0 X1 Y1 [STEPS]
//   key NAME                        + - pageup pagedown home 0..7 p k f1 escape
//   type TEXT | search TEXT         into the search box (search: and Enter)
//   open PATH                       as a file dropped on the window
//   wait SECONDS | wait-idle        idle: loaded, still, full quality drawn
//   screenshot PATH [WxH]           PNG of the view (WxH: re-rendered offscreen)
//   mark                            start of the scale history for "expect scale-rising"
//   mark-memory                     remember the resident memory now
//   log-memory                      print the resident memory and the caches' sizes
//   frame-times PATH                the frames drawn since the last mark, as JSON (benchmarks)
//   expect focus CHROM[:POS[~TOL]]  e.g. chr17:7.66Mb~0.2Mb
//   expect level NAME | expect scale < X | expect scale > X
//   expect scale-rising | expect scale-falling   since the last mark
//   expect error [TEXT] | expect no-error | expect genome NAME
//   expect memory-within PERCENT    resident memory within PERCENT of mark-memory's
//   tool navigate|measure|neighbours  the Tools panel's mode (clicks measure or find neighbours)
//   radius NM                       the neighbours tool's radius
//   expect measured [< X | > X]     a measurement of two picks is shown (its distance in nm)
//   expect neighbours > N | < N     the neighbours tool found more (fewer) than N elements
//   track PATH | colour-map NAME    the Track panel: open a track file (or a built-in), its colour map
//   track-range LO HI               its clip percentiles
//   expect track NAME | expect colour-map MAP   the frame shows track NAME (the rest of the line), in colour map MAP
//   map | map-hover I J             the distance-map panel of the focus copy; the cursor on its cell (I, J)
//   show-panels                     open the panel window (scripts start with it collapsed), for screenshots of the UI
//   expect map-row                  a 3D click marked a row of the map
//   expect highlights > N | < N     regions drawn in the highlight colour
//   quit
//
// Parsing and the expectations are here (GL-free, tested); the viewer
// executes the steps.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/app/input.hpp"

namespace st::app {

struct ScriptStep {
    enum class Op { Wheel, Move, Click, Drag, Key, Type, Search, Open, Wait, WaitIdle, Screenshot, Mark, MarkMemory, LogMemory, FrameTimes, Expect, Tool, Radius, Track, ColourMap, TrackRange, Map, MapHover, ShowPanels, Quit };
    Op op = Op::Quit;
    int line = 0;
    double x = 0, y = 0, x1 = 0, y1 = 0;  // positions; Wheel: x = notches; Wait: x = seconds; Radius: x = nm; TrackRange: x, x1; MapHover: x, y = I, J
    int steps = 0;                        // Drag: intermediate moves
    bool fine = false;                    // Wheel
    Button button = Button::Left;         // Drag
    KeyEvent key;                         // Key
    std::string text;                     // Type, Search, Open, Screenshot (path), Expect (what), Tool (mode), Track, ColourMap
    std::vector<std::string> args;        // Expect: the rest of the line
    int width = 0, height = 0;            // Screenshot: offscreen size (0: the window's)
};

// Throws std::invalid_argument("NAME line N: ...") on an unknown command or bad argument.
std::vector<ScriptStep> parse_script(std::string_view text, const std::string& name);

// What an expectation is checked against.
struct ViewState {
    double scale = 0;                 // representation scale
    std::string level;                // Table 1's name of floor(scale)
    std::string focus_chromosome;     // "chr17"
    int64_t focus_bp = -1;
    std::string genome;               // what is loaded ("built-in human", a file name)
    std::string error;                // the last error shown, "" if none
    std::vector<double> scale_history;  // per drawn frame since the last mark
    double rss_mb = 0, rss_marked_mb = 0;  // resident memory now and at mark-memory (0: not marked)
    std::string generated;            // the status bar's generated-detail note, "" if none in view
    std::string blank;                // the window's message for a level with no data, "" if drawn
    uint64_t instances = 0;           // elements in the last frame
    double measured_nm = -1;          // the measure tool's distance, -1: no measurement
    int64_t neighbours = -1;          // elements the neighbours tool found, -1: none asked
    std::string track, colour_map;    // the track the frame shows and its colour map, "" if none
    int map_row = -1;                 // the distance map's marked row, -1: none
    size_t highlights = 0;            // highlight regions drawn
};

// The navigation part of the state, as every viewer reports it: the
// scale (with the offset, within the journey), Table 1's name of its level,
// the focus chromosome and position.
void set_view(ViewState& v, const Navigator& nav, const Genome& g);

// "" when the expectation holds, else what was expected and what was found.
std::string check(const ScriptStep& expect, const ViewState& state);

}  // namespace st::app
