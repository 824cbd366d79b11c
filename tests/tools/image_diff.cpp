// st_image_diff A.png B.png MEAN PIXELS: compares two images of one size;
// fails (exit 1) when the mean absolute RGB difference exceeds MEAN (of
// 255) or more than PIXELS pixels differ by more than 32 in a channel.
// Used by the scripted viewer test for its screenshot golden.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "core/io/png.hpp"

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: st_image_diff A.png B.png MEAN PIXELS\n");
        return 2;
    }
    try {
        struct Img {
            int width = 0, height = 0;
            std::vector<uint8_t> rgba;
        } a, b;
        st::io::read_png(argv[1], a.width, a.height, a.rgba);
        st::io::read_png(argv[2], b.width, b.height, b.rgba);
        if (a.width != b.width || a.height != b.height) {
            std::fprintf(stderr, "sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
            return 1;
        }
        double sum = 0;
        long off = 0;
        const size_t n = static_cast<size_t>(a.width) * static_cast<size_t>(a.height);
        for (size_t i = 0; i < n; ++i) {
            int worst = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
                sum += d;
                worst = std::max(worst, d);
            }
            off += worst > 32;
        }
        const double mean = sum / (3.0 * static_cast<double>(n));
        std::printf("mean difference %.3f (limit %s), %ld pixels off by more than 32 (limit %s)\n", mean, argv[3], off, argv[4]);
        return mean <= std::atof(argv[3]) && off <= std::atol(argv[4]) ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
