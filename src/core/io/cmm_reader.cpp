// Chrom3D .cmm reader: UCSF Chimera marker XML, as Chrom3D's Model::getCMM
// writes it: <marker_set name=...> of <marker id x y z radius r g b chrID
// beadID/> and <link>s between consecutive markers (ignored). Several
// <marker_set>s in a <marker_sets> root are several models. pugixml gives
// byte offsets; messages turn them into lines.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "core/io/bead_formats.hpp"
#include "core/io/beads.hpp"
#include "core/io/error.hpp"
#include "core/io/text.hpp"

namespace st::io {
namespace {

constexpr double kMaxCoordinate = 1e30;  // file units; beyond this no float holds it
constexpr uint32_t kAssumedBin = 100000;  // bp per marker when beadIDs give no positions

// Lines of byte offsets, for messages.
class LineIndex {
public:
    explicit LineIndex(std::string_view text) {
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') newlines_.push_back(i);
    }
    uint64_t line_of(ptrdiff_t offset) const {
        if (offset < 0) return 0;
        return 1 + static_cast<uint64_t>(std::lower_bound(newlines_.begin(), newlines_.end(), static_cast<size_t>(offset)) -
                                         newlines_.begin());
    }

private:
    std::vector<size_t> newlines_;
};

struct Marker {
    Bead bead;
    std::optional<std::pair<uint32_t, uint32_t>> range;  // from beadID
};

double number_attr(const pugi::xml_node& n, const char* attr, bool required, uint64_t line, const std::string& file) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) {
        if (required) throw InputError(file, line, fmt::format("marker without {}=", attr));
        return 0;
    }
    const auto v = parse_double(trim(a.value()));
    if (!v) throw InputError(file, line, fmt::format("bad {}={}: not a number", attr, quote(a.value())));
    if (std::isfinite(*v) && std::abs(*v) > kMaxCoordinate)
        throw InputError(file, line, fmt::format("{}={} out of range", attr, quote(a.value())));
    return *v;
}

// Chrom3D's beadID is the gtrack id, "chr18:0-150000" (make_gtrack.py);
// nullopt for anything else.
std::optional<std::pair<uint32_t, uint32_t>> parse_bead_id(std::string_view id) {
    const size_t colon = id.rfind(':');
    if (colon == std::string_view::npos) return std::nullopt;
    const std::string_view span = id.substr(colon + 1);
    const size_t dash = span.find('-');
    if (dash == std::string_view::npos) return std::nullopt;
    const auto a = parse_uint(span.substr(0, dash)), b = parse_uint(span.substr(dash + 1));
    if (!a || !b || *a >= *b || *b > 0xFFFFFFF0ull) return std::nullopt;
    return std::pair{static_cast<uint32_t>(*a), static_cast<uint32_t>(*b)};
}

// chrID: the gtrack seqid. make_diploid_gtack.py names the two homologs
// chr1_A and chr1_B: those become two copies of chr1.
void set_chromosome(Bead& b, std::string_view chr_id, uint64_t line, const std::string& file) {
    if (chr_id.empty()) throw InputError(file, line, "marker with an empty chrID");
    for (char c : chr_id)
        if (static_cast<unsigned char>(c) <= ' ')
            throw InputError(file, line, fmt::format("chrID {} is not a chromosome name (it has a space)", quote(chr_id)));
    if (chr_id.size() > 2 && chr_id[chr_id.size() - 2] == '_' && (chr_id.back() == 'A' || chr_id.back() == 'B')) {
        b.chrom = std::string(chr_id.substr(0, chr_id.size() - 2));
        b.copy_label = std::string(1, chr_id.back());
    } else {
        b.chrom = std::string(chr_id);
    }
}

Marker read_marker(const pugi::xml_node& n, const LineIndex& lines, const std::string& file) {
    const uint64_t line = lines.line_of(n.offset_debug());
    Marker m;
    m.bead.line = line;
    m.bead.p = {static_cast<float>(number_attr(n, "x", true, line, file)), static_cast<float>(number_attr(n, "y", true, line, file)),
                static_cast<float>(number_attr(n, "z", true, line, file))};
    m.bead.radius = static_cast<float>(number_attr(n, "radius", false, line, file));
    const pugi::xml_attribute chr = n.attribute("chrID");
    if (!chr) throw InputError(file, line, "marker without chrID= (not a Chrom3D genome model: no chromosome)");
    set_chromosome(m.bead, chr.value(), line, file);
    if (const pugi::xml_attribute id = n.attribute("beadID")) m.range = parse_bead_id(id.value());
    return m;
}

// Positions from beadID where every marker has one; else markers in file
// order per chromosome copy, one bin each.
std::vector<Bead> place(std::vector<Marker>& markers, const ImportOptions& o, const std::string& file,
                        ImportReport& report) {
    std::vector<Bead> beads;
    const bool ids = std::all_of(markers.begin(), markers.end(), [](const Marker& m) { return m.range.has_value(); });
    if (!ids) {
        const uint32_t bin = o.resolution ? o.resolution : kAssumedBin;
        std::map<std::pair<std::string, std::string>, uint64_t> next;
        for (Marker& m : markers) {
            const uint64_t i = next[{m.bead.chrom, m.bead.copy_label}]++;
            if (i * bin > 0xFFFFFFF0ull) throw InputError(file, m.bead.line, "marker position beyond 4 Gb");
            m.bead.start = static_cast<uint32_t>(i * bin);
            beads.push_back(std::move(m.bead));
        }
        report.notes.push_back(fmt::format("{}: markers without a beadID chrom:start-end; placed in file order, {} bp each "
                                           "(set --resolution)", file, bin));
        return beads;
    }
    // Chrom3D's own example (toy-global-example.gtrack) has ids whose end
    // runs into the next bead: those ends are dropped, the starts kept.
    std::map<std::pair<std::string, std::string>, std::vector<Marker*>> by_copy;
    for (Marker& m : markers) by_copy[{m.bead.chrom, m.bead.copy_label}].push_back(&m);
    bool dropped = false;
    for (auto& [key, v] : by_copy) {
        std::sort(v.begin(), v.end(), [](const Marker* a, const Marker* b) { return a->range->first < b->range->first; });
        bool overlap = false;
        for (size_t i = 0; i + 1 < v.size(); ++i) overlap = overlap || v[i]->range->second > v[i + 1]->range->first;
        for (Marker* m : v) {
            m->bead.start = m->range->first;
            m->bead.end = overlap ? 0 : m->range->second;
        }
        dropped = dropped || overlap;
    }
    if (dropped)
        report.notes.push_back(fmt::format("{}: some beadID ranges overlap the next bead; their ends were ignored", file));
    for (Marker& m : markers) beads.push_back(std::move(m.bead));
    return beads;
}

std::vector<pugi::xml_node> marker_sets(const pugi::xml_document& doc, const LineIndex& lines, const std::string& file) {
    const pugi::xml_node root = doc.document_element();
    std::vector<pugi::xml_node> sets;
    if (std::string_view(root.name()) == "marker_set") sets.push_back(root);
    else if (std::string_view(root.name()) == "marker_sets")
        for (pugi::xml_node s : root.children("marker_set")) sets.push_back(s);
    else
        throw InputError(file, lines.line_of(root.offset_debug()),
                         fmt::format("root element <{}>: a .cmm file holds <marker_set> or <marker_sets>", root.name()));
    if (sets.empty()) throw InputError(file, 0, "no <marker_set> in the file");
    return sets;
}

}  // namespace

Genome read_cmm(Bytes bytes, std::string_view name, const ImportOptions& o, ImportReport& report) {
    const std::string file(name);
    const std::string_view text = as_text(bytes);
    const LineIndex lines(text);
    pugi::xml_document doc;
    const pugi::xml_parse_result r = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r) throw InputError(file, lines.line_of(r.offset), fmt::format("not well-formed XML: {}", r.description()));
    const std::vector<pugi::xml_node> sets = marker_sets(doc, lines, file);
    const pugi::xml_node set = sets[pick_model(o, static_cast<uint32_t>(sets.size()), file, report)];
    std::vector<Marker> markers;
    for (pugi::xml_node n : set.children("marker")) markers.push_back(read_marker(n, lines, file));
    if (markers.empty()) throw InputError(file, lines.line_of(set.offset_debug()), "<marker_set> without markers");
    std::vector<Bead> beads = place(markers, o, file, report);
    BeadSource src;
    src.file = file;
    src.what = "markers";
    return genome_from_beads(std::move(beads), src, o, report);
}

}  // namespace st::io
