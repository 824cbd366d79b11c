// What the frame layer draws the molecular levels with: the user's template
// (or the built-in 1AOI) and the reference sequence (a FASTA, or the
// template's own). Shared by render, tour and frame, so that `frame --json`
// says exactly what `render` draws. GL-free.
#pragma once

#include <memory>
#include <string>

#include "core/frame/build_frame.hpp"
#include "core/molecule/template.hpp"

namespace st::io {
class Fasta;
}

namespace st::cli {

class SceneAssets {
public:
    // Empty names: the built-in template, the template's sequence. Throws
    // io::InputError for a file that cannot be read.
    SceneAssets(const std::string& template_file, const std::string& fasta_file);
    ~SceneAssets();
    SceneAssets(const SceneAssets&) = delete;  // assets_ points into this object
    SceneAssets& operator=(const SceneAssets&) = delete;
    const frame::Assets& get() const { return assets_; }
    // The track and highlights drawn over the genome's colours (null: none); not owned.
    void set_overlay(const frame::Overlay* o) { assets_.overlay = o; }

private:
    molecule::NucleosomeTemplate own_template_;
    std::unique_ptr<io::Fasta> fasta_;
    std::unique_ptr<frame::SequenceSource> sequence_;
    frame::Assets assets_;
};

}  // namespace st::cli
