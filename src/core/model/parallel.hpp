// Work split over a few threads, for the core's loops over flat arrays
// (the spatial index's sort, the frame layer's occlusion culling). One
// thread where there are no threads (a browser build without pthreads).
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace st {

// Threads a loop may use: the machine's cores, at most `most`.
inline size_t worker_count(size_t most) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    (void)most;
    return 1;
#else
    return std::clamp<size_t>(std::thread::hardware_concurrency(), 1, std::max<size_t>(most, 1));
#endif
}

// f(0..chunks-1), each on its own thread (the first on this one).
template <class F>
void run_chunks(size_t chunks, F&& f) {
    std::vector<std::thread> threads;
    for (size_t t = 1; t < chunks; ++t) threads.emplace_back([&f, t] { f(t); });
    f(0);
    for (auto& th : threads) th.join();
}

// f(chunk, begin, end) over [0, n) in `chunks` contiguous pieces, one per
// thread (fewer where n is smaller).
template <class F>
void for_chunks(size_t n, size_t chunks, F&& f) {
    chunks = std::max<size_t>(1, std::min(chunks, n));
    const size_t per = (n + chunks - 1) / chunks;
    run_chunks(chunks, [&](size_t t) { f(t, std::min(n, t * per), std::min(n, (t + 1) * per)); });
}

}  // namespace st
