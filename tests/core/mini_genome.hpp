// The small generated genome ("mini" preset) that the core's tests share,
// made once per test process.
#pragma once

#include "core/model/genome.hpp"
#include "core/synth/generator.hpp"

namespace st::test {

inline const Genome& mini() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        synth::apply_preset("mini", o);
        return synth::generate(o);
    }();
    return g;
}

}  // namespace st::test
