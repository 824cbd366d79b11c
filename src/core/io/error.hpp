// The one error type that readers throw on bad input: it names the file, the
// line (or byte offset) and what was wrong. The CLI turns it into exit status 1.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace st::io {

class InputError : public std::runtime_error {
public:
    // line == 0: no line (a whole-file problem).
    InputError(const std::string& file, uint64_t line, const std::string& what)
        : std::runtime_error(format(file, line, what, false)), file_(file), line_(line) {}
    static InputError at_byte(const std::string& file, uint64_t offset, const std::string& what) {
        return InputError(file, offset, what, true);
    }
    const std::string& file() const { return file_; }
    uint64_t line() const { return line_; }

private:
    InputError(const std::string& file, uint64_t pos, const std::string& what, bool bytes)
        : std::runtime_error(format(file, pos, what, bytes)), file_(file), line_(0) {}
    static std::string format(const std::string& file, uint64_t pos, const std::string& what, bool bytes) {
        if (bytes) return file + ": byte " + std::to_string(pos) + ": " + what;
        if (pos == 0) return file + ": " + what;
        return file + ":" + std::to_string(pos) + ": " + what;
    }
    std::string file_;
    uint64_t line_;
};

}  // namespace st::io
