// GSS reader: one pass over the lines, units streamed into per-level arrays.
// A block's units are the children of one element: <gs> units are
// chromosomes, <cs> units loci, <ls> units fibers, <fs> units nucleosomes.
// The j-th child block inside a block belongs to that block's j-th unit.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "core/io/error.hpp"
#include "core/io/gss.hpp"
#include "core/io/text.hpp"

namespace st::io {
namespace {

constexpr const char* kScaleTag[4] = {"gs", "cs", "ls", "fs"};

struct Tmp {
    std::vector<Vec3> pos;
    std::vector<float> radius;
    std::vector<int64_t> start, end;  // -1: no <seq>
    std::vector<uint32_t> parent;
};

struct Block {
    int scale;
    uint64_t number;
    uint64_t line;
    int64_t lt = -1;
    uint32_t first_unit = 0;
    uint32_t units = 0;
    uint32_t child_blocks = 0;
    uint32_t parent = kNoParent;  // element of level scale-1 whose children these units are
};

class Parser {
public:
    Parser(const std::string& file, const ImportOptions& o, ImportReport& r) : file_(file), opt_(o), report_(r) {}

    Genome run(std::string_view text) {
        if (text.empty()) fail(0, "empty file");
        if (const size_t b = find_binary_byte(text); b != std::string_view::npos)
            throw InputError::at_byte(file_, b, fmt::format("not a text file (byte 0x{:02x})", static_cast<unsigned char>(text[b])));
        std::string_view line;
        while (next_line(text, line)) {
            ++line_no_;
            const std::string_view s = trim(line);
            if (s.empty()) continue;
            handle(s);
        }
        if (!stack_.empty()) {
            const Block& b = stack_.back();
            fail(line_no_, fmt::format("end of file inside <{}>{} block opened at line {} (missing </{}>)",
                                       kScaleTag[b.scale], b.number, b.line, kScaleTag[b.scale]));
        }
        return build();
    }

private:
    [[noreturn]] void fail(uint64_t line, const std::string& what) const { throw InputError(file_, line, what); }

    // "<tag>content</tag>" at the start of s: returns content and advances s.
    std::optional<std::string_view> take_element(std::string_view& s, std::string_view tag) const {
        const std::string open = fmt::format("<{}>", tag), close = fmt::format("</{}>", tag);
        if (s.substr(0, open.size()) != open) return std::nullopt;
        const size_t e = s.find(close, open.size());
        if (e == std::string_view::npos) fail(line_no_, fmt::format("'<{}>' without '</{}>' on the same line", tag, tag));
        std::string_view content = trim(s.substr(open.size(), e - open.size()));
        s.remove_prefix(e + close.size());
        s = trim(s);
        return content;
    }

    uint64_t number(std::string_view s, const char* what) const {
        const auto v = parse_uint(trim(s));
        if (!v) fail(line_no_, fmt::format("expected a non-negative integer for {}, found {}", what, quote(s)));
        return *v;
    }

    void handle(std::string_view s) {
        if (s.front() != '<') fail(line_no_, fmt::format("expected a tag, found {}", quote(s)));
        std::string_view rest = s;
        if (auto v = take_element(rest, "sp")) {
            assembly_ = std::string(*v);
            return expect_end(rest);
        }
        if (auto v = take_element(rest, "ens-chr")) {
            if (v->empty()) fail(line_no_, "empty chromosome name in <ens-chr>");
            chr_ = normalise_chromosome_name(*v);
            return expect_end(rest);
        }
        if (auto v = take_element(rest, "lc-seq")) return expect_end(rest);
        if (auto v = take_element(rest, "lt")) return handle_lt(number(*v, "<lt>"), rest);
        if (s.rfind("<un", 0) == 0 && s.size() > 3 && (s[3] == ' ' || s[3] == '\t')) return handle_unit(s);
        for (int sc = 0; sc < 4; ++sc) {
            const std::string open = fmt::format("<{}>", kScaleTag[sc]), close = fmt::format("</{}>", kScaleTag[sc]);
            if (s.rfind(close, 0) == 0) {
                expect_end(trim(s.substr(close.size())));
                return close_block(sc);
            }
            if (s.rfind(open, 0) == 0) return open_block(sc, number(s.substr(open.size()), fmt::format("<{}> block number", kScaleTag[sc]).c_str()));
        }
        const size_t e = s.find('>');
        fail(line_no_, fmt::format("unknown tag {}", quote(s.substr(0, e == std::string_view::npos ? s.size() : e + 1))));
    }

    void expect_end(std::string_view rest) const {
        if (!trim(rest).empty()) fail(line_no_, fmt::format("unexpected text after the tag: {}", quote(rest)));
    }

    void open_block(int sc, uint64_t n) {
        Block b{sc, n, line_no_};
        const Block* outer = stack_.empty() ? nullptr : &stack_.back();
        if (sc == 0) {
            if (outer) fail(line_no_, "<gs> block inside another block");
            if (have_gs_) fail(line_no_, "second <gs> block");
            have_gs_ = true;
        } else if (sc == 1) {
            if (outer && outer->scale != 0) fail(line_no_, fmt::format("<cs> block inside a <{}> block", kScaleTag[outer->scale]));
            if (have_gs_) {
                if (gs_matched_ >= tmp_[0].pos.size())
                    fail(line_no_, fmt::format("more <cs> blocks than the {} chromosomes of the <gs> block", tmp_[0].pos.size()));
                b.parent = gs_matched_++;
            } else {
                if (chr_.empty()) fail(line_no_, "<cs> block without a chromosome name (<ens-chr>) before it");
                b.parent = add_chromosome(chr_, -1, -1);
            }
        } else {
            if (!outer || outer->scale != sc - 1)
                fail(line_no_, fmt::format("<{}> block must be inside a <{}> block", kScaleTag[sc], kScaleTag[sc - 1]));
            Block& o = stack_.back();
            b.parent = o.first_unit + o.child_blocks++;
        }
        b.first_unit = static_cast<uint32_t>(tmp_[sc].pos.size());
        max_scale_ = std::max(max_scale_, sc);
        stack_.push_back(b);
    }

    void close_block(int sc) {
        if (stack_.empty()) fail(line_no_, fmt::format("'</{}>' closes no open block", kScaleTag[sc]));
        const Block& b = stack_.back();
        if (b.scale != sc)
            fail(line_no_, fmt::format("'</{}>' does not match the open <{}>{} block from line {}", kScaleTag[sc],
                                       kScaleTag[b.scale], b.number, b.line));
        if (b.lt >= 0 && static_cast<uint64_t>(b.lt) != b.units)
            fail(line_no_, fmt::format("<{}>{} block from line {} declares <lt>{}</lt> but has {} unit lines",
                                       kScaleTag[sc], b.number, b.line, b.lt, b.units));
        if (b.child_blocks > b.units)
            fail(line_no_, fmt::format("<{}>{} block from line {} has {} child blocks for {} units", kScaleTag[sc],
                                       b.number, b.line, b.child_blocks, b.units));
        stack_.pop_back();
    }

    void handle_lt(uint64_t k, std::string_view rest) {
        expect_end(rest);
        if (stack_.empty()) fail(line_no_, "<lt> outside any block");
        Block& b = stack_.back();
        if (b.lt >= 0) fail(line_no_, "second <lt> in one block");
        if (b.units > 0) fail(line_no_, "<lt> after the block's unit lines");
        if (k > 0xFFFFFFFFull) fail(line_no_, fmt::format("<lt>{}</lt> is too large", k));
        b.lt = static_cast<int64_t>(k);
    }

    uint32_t add_chromosome(const std::string& name, int64_t s, int64_t e) {
        names_.push_back(name);
        Tmp& t = tmp_[0];
        t.pos.push_back({});
        t.radius.push_back(0);
        t.start.push_back(s);
        t.end.push_back(e);
        return static_cast<uint32_t>(t.pos.size() - 1);
    }

    void handle_unit(std::string_view s) {
        if (stack_.empty()) fail(line_no_, "unit line outside any block");
        Block& b = stack_.back();
        const size_t gt = s.find('>');
        if (gt == std::string_view::npos) fail(line_no_, "unit tag '<un I>' is not closed");
        const uint64_t id = number(s.substr(3, gt - 3), "the unit index");
        const size_t close = s.find("</un>", gt);
        if (close == std::string_view::npos) fail(line_no_, "unit line without '</un>'");
        std::string_view f[5];
        bool more = false;
        const size_t nf = split_fields(s.substr(gt + 1, close - gt - 1), f, 4, &more);
        if (nf != 4 || more) fail(line_no_, "a unit needs four numbers: x y z r");
        double v[4];
        for (int i = 0; i < 4; ++i) {
            const auto d = parse_double(f[i]);
            if (!d) fail(line_no_, fmt::format("bad number {} in unit {}", quote(f[i]), id));
            if (!std::isfinite(*d)) fail(line_no_, fmt::format("number {} in unit {} is not finite", quote(f[i]), id));
            v[i] = *d;
        }
        if (!(v[3] > 0)) fail(line_no_, fmt::format("unit {} has radius {} (must be positive)", id, v[3]));
        std::string_view rest = trim(s.substr(close + 5));
        int64_t start = -1, end = -1;
        if (auto seq = take_element(rest, "seq")) {
            std::string_view se[2];
            bool m2 = false;
            if (split_fields(*seq, se, 2, &m2) != 2 || m2) fail(line_no_, "<seq> needs two integers: start end");
            start = static_cast<int64_t>(number(se[0], "the <seq> start"));
            end = static_cast<int64_t>(number(se[1], "the <seq> end"));
            if (end < start) fail(line_no_, fmt::format("<seq>{} {}</seq> ends before it starts", start, end));
            if (end > 0xFFFFFFFFll) fail(line_no_, "<seq> end beyond 4 Gb");
            have_seq_ = true;
        }
        std::string unit_chr;
        if (auto c = take_element(rest, "ens-chr")) unit_chr = normalise_chromosome_name(*c);
        take_element(rest, "lc-seq");
        expect_end(rest);

        if (id <= max_id_ && !ids_.empty()) ids_increasing_ = false;
        max_id_ = std::max(max_id_, id);
        ids_.push_back({id, line_no_});

        const Vec3 p{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
        if (b.scale == 0) {
            if (unit_chr.empty()) fail(line_no_, "a <gs> unit (a chromosome) needs its name: <ens-chr>C</ens-chr>");
            const uint32_t c = add_chromosome(unit_chr, start, end);
            tmp_[0].pos[c] = p;
            tmp_[0].radius[c] = static_cast<float>(v[3]);
        } else {
            if (!unit_chr.empty()) fail(line_no_, "<ens-chr> on a unit is only allowed in the <gs> block");
            Tmp& t = tmp_[b.scale];
            t.pos.push_back(p);
            t.radius.push_back(static_cast<float>(v[3]));
            t.start.push_back(start);
            t.end.push_back(end);
            t.parent.push_back(b.parent);
        }
        ++b.units;
    }

    void check_ids() {
        if (ids_increasing_) return;
        std::sort(ids_.begin(), ids_.end());
        for (size_t i = 1; i < ids_.size(); ++i)
            if (ids_[i].first == ids_[i - 1].first)
                fail(std::max(ids_[i].second, ids_[i - 1].second),
                     fmt::format("unit index {} repeated (first at line {})", ids_[i].first,
                                 std::min(ids_[i].second, ids_[i - 1].second)));
    }

    void resolve_ranges(int levels) {
        // Convention: votes from consecutive siblings that both carry <seq>.
        uint64_t half_open = 0, inclusive = 0;
        for (int k = 1; k < levels; ++k) {
            const Tmp& t = tmp_[k];
            for (size_t i = 0; i + 1 < t.pos.size(); ++i) {
                if (t.parent[i] != t.parent[i + 1] || t.end[i] < 0 || t.start[i + 1] < 0) continue;
                if (t.end[i] == t.start[i + 1]) ++half_open;
                else if (t.end[i] + 1 == t.start[i + 1]) ++inclusive;
            }
        }
        if (inclusive > half_open) {
            for (int k = 0; k < levels; ++k)
                for (auto& s : tmp_[k].start)
                    if (s > 0) --s;
            report_.notes.push_back(fmt::format("{}: <seq> ranges read as 1-based inclusive", file_));
        } else if (have_seq_) {
            report_.notes.push_back(fmt::format("{}: <seq> ranges read as 0-based half-open", file_));
        }
        // Children without ranges under a parent with one: split it evenly.
        for (int k = 1; k < levels; ++k) {
            Tmp& t = tmp_[k];
            const Tmp& up = tmp_[k - 1];
            for (size_t b = 0; b < t.pos.size();) {
                size_t e = b;
                bool none = true;
                while (e < t.pos.size() && t.parent[e] == t.parent[b]) none &= t.start[e++] < 0;
                const uint32_t p = t.parent[b];
                if (none && up.start[p] >= 0) {
                    const double span = static_cast<double>(up.end[p] - up.start[p]) / static_cast<double>(e - b);
                    for (size_t i = b; i < e; ++i) {
                        t.start[i] = up.start[p] + static_cast<int64_t>(std::floor(span * static_cast<double>(i - b)));
                        t.end[i] = up.start[p] + static_cast<int64_t>(std::floor(span * static_cast<double>(i - b + 1)));
                    }
                    if (span < 1) fail(0, fmt::format("a {} has more children than base pairs", level_name(static_cast<LevelId>(k - 1))));
                }
                b = e;
            }
        }
        // Bottom-up: the union of the children, or nominal consecutive spans.
        static constexpr int64_t kNominal[4] = {0, 1000000, 20000, 200};
        uint64_t nominal = 0;
        for (int k = levels - 1; k >= 0; --k) {
            Tmp& t = tmp_[k];
            const Tmp* down = k + 1 < levels ? &tmp_[k + 1] : nullptr;
            std::vector<int64_t> cmin(t.pos.size(), -1), cmax(t.pos.size(), -1);
            if (down)
                for (size_t j = 0; j < down->pos.size(); ++j) {
                    const uint32_t p = down->parent[j];
                    if (down->start[j] < 0) continue;
                    if (cmin[p] < 0 || down->start[j] < cmin[p]) cmin[p] = down->start[j];
                    cmax[p] = std::max(cmax[p], down->end[j]);
                }
            std::map<uint32_t, int64_t> cursor;  // per chromosome
            for (size_t i = 0; i < t.pos.size(); ++i) {
                const uint32_t chrom = k == 0 ? static_cast<uint32_t>(i) : chrom_of(k, i);
                if (t.start[i] < 0) {
                    if (cmin[i] >= 0) {
                        t.start[i] = cmin[i];
                        t.end[i] = cmax[i];
                    } else {
                        const int64_t span = k == 0 ? 1 : kNominal[k];
                        t.start[i] = cursor[chrom];
                        t.end[i] = t.start[i] + span;
                        ++nominal;
                    }
                }
                cursor[chrom] = std::max(cursor[chrom], t.end[i]);
            }
        }
        if (nominal)
            report_.notes.push_back(fmt::format("{}: {} units have no <seq> range; gave them nominal consecutive ranges", file_, nominal));
    }

    uint32_t chrom_of(int k, size_t i) const {
        uint32_t e = static_cast<uint32_t>(i);
        for (int l = k; l > 0; --l) e = tmp_[l].parent[e];
        return e;
    }

    Genome build() {
        if (tmp_[0].pos.empty() && max_scale_ < 1) fail(0, "no GSS blocks in file");
        check_ids();
        const int levels = max_scale_ + 1;
        const bool from_gs = have_gs_;
        resolve_ranges(levels);
        Genome g;
        g.assembly = opt_.assembly.empty() ? assembly_ : opt_.assembly;
        g.level_count = levels;
        std::map<std::string, uint16_t> seen;
        for (size_t c = 0; c < names_.size(); ++c) {
            const auto end = tmp_[0].end[c];
            if (end > 0xFFFFFFFFll) fail(0, "chromosome longer than 4 Gb");
            g.chromosomes.push_back({names_[c], Copy::Unknown, seen[names_[c]]++, static_cast<uint32_t>(end)});
        }
        for (int k = 0; k < levels; ++k) {
            Tmp& t = tmp_[k];
            Level& lv = g.levels[k];
            lv.pos = std::move(t.pos);
            lv.radius = std::move(t.radius);
            lv.parent = std::move(t.parent);
            lv.start.resize(t.start.size());
            lv.end.resize(t.end.size());
            for (size_t i = 0; i < t.start.size(); ++i) {
                lv.start[i] = static_cast<uint32_t>(t.start[i]);
                lv.end[i] = static_cast<uint32_t>(t.end[i]);
            }
        }
        if (auto err = finish_levels(g); !err.empty()) fail(0, "inconsistent structure: " + err);
        // GMOL writes the placeholder radius 1.0 everywhere: it carries no size.
        bool placeholder_radius[4] = {};
        for (int k = 0; k < levels; ++k)
            placeholder_radius[k] = g.levels[k].radius.empty() && g.levels[k].uniform_radius == 1.0f;
        auto placeholder = [&](int k) { return placeholder_radius[k]; };
        apply_physical_scale(g, opt_, report_, file_);
        for (int k = 1; k < levels; ++k)
            if (placeholder(k)) derive_touching_radius(g, static_cast<LevelId>(k), report_, file_, "every radius in the file is the placeholder 1.0");
        // Chromosome spheres come from the <gs> block when it gives distinct
        // radii; otherwise they enclose the chromosome's finer units.
        if (levels > 1 && (!from_gs || placeholder(0))) derive_chromosome_spheres(g);
        else if (levels == 1 && placeholder(0))
            derive_touching_radius(g, LevelId::Chromosome, report_, file_, "every radius in the file is the placeholder 1.0");
        if (auto err = validate(g); !err.empty()) fail(0, "inconsistent structure: " + err);
        compute_bounds(g);
        return g;
    }

    const std::string& file_;
    const ImportOptions& opt_;
    ImportReport& report_;
    uint64_t line_no_ = 0;
    std::string assembly_, chr_;
    std::vector<std::string> names_;
    std::vector<Block> stack_;
    Tmp tmp_[4];
    bool have_gs_ = false, have_seq_ = false, ids_increasing_ = true;
    uint32_t gs_matched_ = 0;
    int max_scale_ = 0;
    uint64_t max_id_ = 0;
    std::vector<std::pair<uint64_t, uint64_t>> ids_;
};

}  // namespace

Genome parse_gss(std::string_view text, const std::string& file, const ImportOptions& o, ImportReport& report) {
    Parser p(file, o, report);
    return p.run(text);
}

Genome read_gss(std::span<const uint8_t> bytes, std::string_view name, const ImportOptions& o, ImportReport& report) {
    return parse_gss(as_text(bytes), std::string(name), o, report);
}

}  // namespace st::io
