// One level of the max-depth pyramid (render/depth_pyramid.cpp): each texel
// the largest window depth of the pixels it stands for, as the bits of the
// float (non-negative floats order as their bits do). Level 0 reads the
// layer's depth, kDepthPyramidBlockPx pixels a side per texel, and counts
// pixels outside `u_valid` (not cleared this frame) and outside the target
// as far; the next levels read the level below, two texels a side.
uniform highp sampler2D u_depth;
uniform highp usampler2D u_below;  // its base level: the level below
uniform bool u_first;
uniform ivec4 u_valid;   // x0, y0, x1, y1 (exclusive), pixels, GL window rows
uniform ivec2 u_below_size;  // texels of the level below (level 0: the target's pixels)
const int kDepthPyramidBlockPx = 4;  // depth_pyramid.cpp's kBlockPx

out uint o_depth;

void main() {
    ivec2 t = ivec2(gl_FragCoord.xy);
    float m = 0.0;
    if (u_first) {
        for (int dy = 0; dy < kDepthPyramidBlockPx; ++dy)
            for (int dx = 0; dx < kDepthPyramidBlockPx; ++dx) {
                ivec2 p = t * kDepthPyramidBlockPx + ivec2(dx, dy);
                bool inside = all(greaterThanEqual(p, u_valid.xy)) && all(lessThan(p, u_valid.zw));
                m = max(m, inside ? texelFetch(u_depth, p, 0).r : 1.0);
            }
    } else {
        for (int k = 0; k < 4; ++k) {
            ivec2 p = t * 2 + ivec2(k & 1, k >> 1);
            m = max(m, all(lessThan(p, u_below_size)) ? uintBitsToFloat(texelFetch(u_below, p, 0).r) : 1.0);
        }
    }
    o_depth = floatBitsToUint(m);
}
