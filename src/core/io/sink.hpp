// Where the memory writers put their bytes: a callable that takes each piece
// in order. The file writers (st_io_files) pass one that writes an AtomicFile;
// a browser build passes one that appends to a buffer.
#pragma once

#include <cstddef>
#include <functional>

namespace st::io {

using ByteSink = std::function<void(const void* data, size_t size)>;

}  // namespace st::io
