#include "core/app/script.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>

#include "core/app/search.hpp"
#include "core/io/text.hpp"
#include "core/scale/semantic.hpp"

namespace st::app {
namespace {

std::vector<std::string> words(std::string_view line) {
    std::vector<std::string> w;
    std::istringstream in{std::string(line)};
    for (std::string s; in >> s;) w.push_back(s);
    return w;
}

double number(const std::string& s, const std::string& where) {
    const auto v = io::parse_double(s);
    if (!v || !std::isfinite(*v)) throw std::invalid_argument(fmt::format("{}: '{}' is not a number", where, s));
    return *v;
}

// The rest of the line after the command word.
std::string rest(std::string_view line, const std::string& cmd) {
    const size_t at = line.find(cmd);
    return std::string(io::trim(line.substr(at + cmd.size())));
}

}  // namespace

std::vector<ScriptStep> parse_script(std::string_view text, const std::string& name) {
    std::vector<ScriptStep> steps;
    std::string_view line;
    int n = 0;
    while (io::next_line(text, line)) {
        ++n;
        if (const size_t hash = line.find('#'); hash != std::string_view::npos && line.substr(0, hash).find_first_not_of(" \t") == std::string_view::npos)
            line = line.substr(0, hash);
        line = io::trim(line);
        if (line.empty()) continue;
        const auto w = words(line);
        const std::string where = fmt::format("{} line {}", name, n);
        auto need = [&](size_t k, const char* usage) {
            if (w.size() < k) throw std::invalid_argument(fmt::format("{}: usage: {}", where, usage));
        };
        ScriptStep s;
        s.line = n;
        const std::string& c = w[0];
        if (c == "wheel") {
            need(2, "wheel N [fine]");
            s.op = ScriptStep::Op::Wheel;
            s.x = number(w[1], where);
            s.fine = w.size() > 2 && w[2] == "fine";
        } else if (c == "move" || c == "click") {
            need(3, "move|click X Y");
            s.op = c == "move" ? ScriptStep::Op::Move : ScriptStep::Op::Click;
            s.x = number(w[1], where);
            s.y = number(w[2], where);
        } else if (c == "drag") {
            need(6, "drag left|right|middle X0 Y0 X1 Y1 [STEPS]");
            s.op = ScriptStep::Op::Drag;
            if (w[1] == "left") s.button = Button::Left;
            else if (w[1] == "right") s.button = Button::Right;
            else if (w[1] == "middle") s.button = Button::Middle;
            else throw std::invalid_argument(fmt::format("{}: button '{}' is not left, right or middle", where, w[1]));
            s.x = number(w[2], where);
            s.y = number(w[3], where);
            s.x1 = number(w[4], where);
            s.y1 = number(w[5], where);
            s.steps = w.size() > 6 ? static_cast<int>(number(w[6], where)) : 10;
            if (s.steps < 1 || s.steps > 10000) throw std::invalid_argument(fmt::format("{}: STEPS is 1 to 10000", where));
        } else if (c == "key") {
            need(2, "key NAME");
            s.op = ScriptStep::Op::Key;
            const auto k = key_from_name(w[1]);
            if (!k) throw std::invalid_argument(fmt::format("{}: unknown key '{}' (+ - pageup pagedown home 0-7 p k f1 escape)", where, w[1]));
            s.key = *k;
        } else if (c == "type" || c == "search" || c == "open") {
            need(2, "type|search|open TEXT");
            s.op = c == "type" ? ScriptStep::Op::Type : c == "search" ? ScriptStep::Op::Search : ScriptStep::Op::Open;
            s.text = rest(line, c);
        } else if (c == "wait") {
            need(2, "wait SECONDS");
            s.op = ScriptStep::Op::Wait;
            s.x = number(w[1], where);
            if (s.x < 0 || s.x > 3600) throw std::invalid_argument(fmt::format("{}: wait 0 to 3600 seconds", where));
        } else if (c == "wait-idle") {
            s.op = ScriptStep::Op::WaitIdle;
        } else if (c == "screenshot") {
            need(2, "screenshot PATH [WxH]");
            s.op = ScriptStep::Op::Screenshot;
            s.text = w[1];
            if (w.size() > 2 && (std::sscanf(w[2].c_str(), "%dx%d", &s.width, &s.height) != 2 || s.width < 16 || s.height < 16 ||
                                 s.width > 8192 || s.height > 8192))
                throw std::invalid_argument(fmt::format("{}: size '{}' is not WIDTHxHEIGHT (16 to 8192)", where, w[2]));
        } else if (c == "mark") {
            s.op = ScriptStep::Op::Mark;
        } else if (c == "frame-times") {
            need(2, "frame-times PATH");
            s.op = ScriptStep::Op::FrameTimes;
            s.text = w[1];
        } else if (c == "mark-memory") {
            s.op = ScriptStep::Op::MarkMemory;
        } else if (c == "log-memory") {
            s.op = ScriptStep::Op::LogMemory;
        } else if (c == "expect") {
            need(2, "expect focus|level|scale|scale-rising|scale-falling|error|no-error|genome|generated|not-generated|blank|drawn|measured|neighbours|track|colour-map|map-row|highlights ...");
            s.op = ScriptStep::Op::Expect;
            s.text = w[1];
            s.args.assign(w.begin() + 2, w.end());
            const std::string& e = s.text;
            if (e == "focus" || e == "level" || e == "genome" || e == "track" || e == "colour-map")
                need(3, "expect focus|level|genome|track|colour-map VALUE");
            else if (e == "memory-within") {
                need(3, "expect memory-within PERCENT");
                std::string pct = w[2];
                if (!pct.empty() && pct.back() == '%') pct.pop_back();
                s.args[0] = pct;
                number(pct, where);
            }
            else if (e == "scale" || e == "neighbours" || e == "highlights") {
                need(4, "expect scale|neighbours|highlights < X | > X");
                if (w[2] != "<" && w[2] != ">") throw std::invalid_argument(fmt::format("{}: expect {} < X or > X", where, e));
                number(w[3], where);
            } else if (e == "measured") {
                if (w.size() != 2 && (w.size() != 4 || (w[2] != "<" && w[2] != ">")))
                    throw std::invalid_argument(fmt::format("{}: usage: expect measured [< X | > X]", where));
                if (w.size() == 4) number(w[3], where);
            } else if (e != "scale-rising" && e != "scale-falling" && e != "error" && e != "no-error" && e != "generated" &&
                       e != "not-generated" && e != "blank" && e != "drawn" && e != "map-row")
                throw std::invalid_argument(fmt::format("{}: unknown expectation '{}'", where, e));
            if (e == "level" && !scale::semantic_from_name(w[2]))
                throw std::invalid_argument(fmt::format("{}: unknown level '{}'", where, w[2]));
        } else if (c == "tool") {
            need(2, "tool navigate|measure|neighbours");
            if (w[1] != "navigate" && w[1] != "measure" && w[1] != "neighbours")
                throw std::invalid_argument(fmt::format("{}: tool '{}' is not navigate, measure or neighbours", where, w[1]));
            s.op = ScriptStep::Op::Tool;
            s.text = w[1];
        } else if (c == "radius") {
            need(2, "radius NM");
            s.op = ScriptStep::Op::Radius;
            s.x = number(w[1], where);
            if (s.x <= 0) throw std::invalid_argument(fmt::format("{}: the radius is > 0 nm", where));
        } else if (c == "track" || c == "colour-map") {
            need(2, "track PATH | colour-map NAME");
            s.op = c == "track" ? ScriptStep::Op::Track : ScriptStep::Op::ColourMap;
            s.text = rest(line, c);
        } else if (c == "track-range") {
            need(3, "track-range LO HI");
            s.op = ScriptStep::Op::TrackRange;
            s.x = number(w[1], where);
            s.x1 = number(w[2], where);
            if (!(s.x >= 0 && s.x < s.x1 && s.x1 <= 100)) throw std::invalid_argument(fmt::format("{}: track-range LO HI: 0 <= LO < HI <= 100", where));
        } else if (c == "show-panels") {
            s.op = ScriptStep::Op::ShowPanels;
        } else if (c == "map") {
            s.op = ScriptStep::Op::Map;
        } else if (c == "map-hover") {
            need(3, "map-hover I J");
            s.op = ScriptStep::Op::MapHover;
            s.x = number(w[1], where);
            s.y = number(w[2], where);
            if (s.x < 0 || s.y < 0) throw std::invalid_argument(fmt::format("{}: map-hover I J: bins from 0", where));
        } else if (c == "quit") {
            s.op = ScriptStep::Op::Quit;
        } else {
            throw std::invalid_argument(fmt::format("{}: unknown command '{}'", where, c));
        }
        steps.push_back(std::move(s));
    }
    return steps;
}

std::string check(const ScriptStep& s, const ViewState& v) {
    const std::string& e = s.text;
    const std::string line = fmt::format("line {}: ", s.line);
    if (e == "focus") {
        const std::string& want = s.args[0];
        const size_t colon = want.find(':');
        const std::string chrom = want.substr(0, colon);
        if (chrom != v.focus_chromosome) return line + fmt::format("expected the focus on {}, found {}", chrom, v.focus_chromosome);
        if (colon == std::string::npos) return "";
        std::string pos = want.substr(colon + 1), tol = "1Mb";
        if (const size_t t = pos.find('~'); t != std::string::npos) {
            tol = pos.substr(t + 1);
            pos = pos.substr(0, t);
        }
        const int64_t at = parse_bp(pos), within = parse_bp(tol);
        if (v.focus_bp < 0 || std::llabs(v.focus_bp - at) > within)
            return line + fmt::format("expected the focus within {} of {}:{}, found {}:{}", tol, chrom, with_commas(static_cast<uint64_t>(at)),
                                      v.focus_chromosome, v.focus_bp < 0 ? std::string("(no position)") : with_commas(static_cast<uint64_t>(v.focus_bp)));
        return "";
    }
    if (e == "level") return s.args[0] == v.level ? "" : line + fmt::format("expected level {}, found {} (scale {:.3f})", s.args[0], v.level, v.scale);
    if (e == "scale") {
        const double x = *io::parse_double(s.args[1]);
        const bool ok = s.args[0] == "<" ? v.scale < x : v.scale > x;
        return ok ? "" : line + fmt::format("expected scale {} {}, found {:.4f}", s.args[0], x, v.scale);
    }
    if (e == "measured") {
        if (v.measured_nm < 0) return line + "expected a measurement of two picked elements; there is none";
        if (s.args.empty()) return "";
        const double x = *io::parse_double(s.args[1]);
        const bool ok = s.args[0] == "<" ? v.measured_nm < x : v.measured_nm > x;
        return ok ? "" : line + fmt::format("expected a measured distance {} {} nm, found {:.1f} nm", s.args[0], x, v.measured_nm);
    }
    if (e == "neighbours") {
        const double x = *io::parse_double(s.args[1]);
        const bool ok = v.neighbours >= 0 && (s.args[0] == "<" ? static_cast<double>(v.neighbours) < x : static_cast<double>(v.neighbours) > x);
        return ok ? "" : line + fmt::format("expected neighbours {} {}, found {}", s.args[0], x,
                                            v.neighbours < 0 ? std::string("none asked for") : std::to_string(v.neighbours));
    }
    if (e == "map-row") return v.map_row >= 0 ? "" : line + "expected a marked row of the distance map; none is";
    if (e == "highlights") {
        const double x = *io::parse_double(s.args[1]);
        const auto n = static_cast<double>(v.highlights);
        return (s.args[0] == "<" ? n < x : n > x) ? "" : line + fmt::format("expected highlights {} {}, found {}", s.args[0], x, v.highlights);
    }
    if (e == "track") {
        std::string want;
        for (const auto& a : s.args) want += (want.empty() ? "" : " ") + a;
        return v.track == want ? "" : line + fmt::format("expected track '{}' shown, found {}", want, v.track.empty() ? "none" : "'" + v.track + "'");
    }
    if (e == "colour-map")
        return v.colour_map == s.args[0] ? "" : line + fmt::format("expected colour map {}, found {}", s.args[0], v.colour_map.empty() ? "none" : v.colour_map);
    if (e == "scale-rising" || e == "scale-falling") {
        const auto& h = v.scale_history;
        if (h.size() < 2) return line + fmt::format("expected the scale to change over several frames, {} drawn since the mark", h.size());
        const double sign = e == "scale-rising" ? 1 : -1;
        for (size_t i = 1; i < h.size(); ++i)
            if (sign * (h[i] - h[i - 1]) < -1e-9)
                return line + fmt::format("expected the scale to {} at every frame; frame {}: {:.4f} -> {:.4f}", e == "scale-rising" ? "rise" : "fall", i,
                                          h[i - 1], h[i]);
        if (sign * (h.back() - h.front()) <= 0) return line + fmt::format("expected the scale to change; it stayed at {:.4f}", h.front());
        return "";
    }
    if (e == "error") {
        if (v.error.empty()) return line + "expected an error to be shown, none is";
        std::string want;
        for (const auto& a : s.args) want += (want.empty() ? "" : " ") + a;
        if (!want.empty() && v.error.find(want) == std::string::npos)
            return line + fmt::format("expected an error with '{}', found '{}'", want, v.error);
        return "";
    }
    if (e == "memory-within") {
        const double pct = *io::parse_double(s.args[0]);
        if (v.rss_marked_mb <= 0) return line + "expect memory-within needs a mark-memory before it";
        const double change = 100 * (v.rss_mb - v.rss_marked_mb) / v.rss_marked_mb;
        return std::abs(change) <= pct ? ""
                                       : line + fmt::format("expected resident memory within {}% of {:.1f} MB, found {:.1f} MB ({:+.1f}%)", pct,
                                                            v.rss_marked_mb, v.rss_mb, change);
    }
    if (e == "generated") return !v.generated.empty() ? "" : line + "expected the status bar to say the detail is generated; it does not";
    if (e == "not-generated") return v.generated.empty() ? "" : line + "expected no generated detail in view, found '" + v.generated + "'";
    if (e == "blank") return !v.blank.empty() ? "" : line + "expected the message for a level with no data; the level is drawn";
    if (e == "drawn")
        return v.blank.empty() && v.instances > 0 ? ""
               : line + fmt::format("expected the level drawn with content; {}", v.blank.empty() ? "the frame is empty" : v.blank);
    if (e == "no-error") return v.error.empty() ? "" : line + fmt::format("expected no error, found '{}'", v.error);
    if (e == "genome") return v.genome.find(s.args[0]) != std::string::npos ? "" : line + fmt::format("expected genome {}, found {}", s.args[0], v.genome);
    return line + "unknown expectation " + e;
}

void set_view(ViewState& v, const Navigator& nav, const Genome& g) {
    v.scale = std::clamp(nav.scale() + nav.offset(), 0.0, static_cast<double>(scale::kSemanticCount - 1));
    v.level = std::string(scale::info(static_cast<scale::Semantic>(std::min(static_cast<int>(v.scale), scale::kSemanticCount - 1))).name);
    const auto spec = nav.focus_spec(g);
    v.focus_chromosome = spec.chromosome;
    v.focus_bp = spec.bp;
}

}  // namespace st::app
