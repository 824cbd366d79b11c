// Shades one layer and blends it over what is drawn: 3D (diffuse light and
// SSAO) mixed with flat by the flattening, the mask that keeps the layer
// inside its parents' screen area in the layer below, the outline, and the
// highlight (ids drawn lighter: a new one needs no new geometry). Each of
// these is a program variant (AO, MASKED, OUTLINE, HIGHLIGHT), not a
// uniform branch: llvmpipe runs both sides of a branch for every pixel.
in vec2 v_uv;
uniform sampler2D u_albedo;
uniform sampler2D u_normal;
uniform sampler2D u_ao;
uniform usampler2D u_ids;
uniform usampler2D u_mask_ids;   // ids of the mask layer
uniform ivec4 u_mask_rect;       // pixels [xy, zw) where the mask layer drew this frame
uniform float u_mask_strength;   // 1: hidden where the mask fails; less: that transparent
uniform float u_flatten;
uniform float u_opacity;
uniform float u_ao_strength;
uniform vec3 u_outline_colour;
const int kMaxHighlightRanges = 16;      // frame::kMaxHighlightRanges
uniform uvec2 u_highlight_ids[kMaxHighlightRanges];  // [begin, end) of ids drawn lighter
uniform int u_highlight_ranges;
uniform float u_highlight_amount;
out vec4 o_colour;

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 alb = texelFetch(u_albedo, px, 0);
    bool covered = alb.a > 0.0;
#ifdef OUTLINE
    {
        // One outline around the whole shape: covered pixels near uncovered ones.
        ivec2 size = textureSize(u_albedo, 0);
        bool edge = false;
        for (int dy = -1; dy <= 1 && !edge; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                ivec2 q = clamp(px + ivec2(dx, dy), ivec2(0), size - 1);
                if ((texelFetch(u_albedo, q, 0).a > 0.0) != covered) { edge = true; break; }
            }
        if (edge) { o_colour = vec4(u_outline_colour, u_opacity); return; }
    }
#endif
    if (!covered) discard;
    float coverage = 1.0;
#ifdef MASKED
    {
        uvec2 ids = texelFetch(u_ids, px, 0).xy;
        bool in_mask = all(greaterThanEqual(px, u_mask_rect.xy)) && all(lessThan(px, u_mask_rect.zw));
        uvec2 below = in_mask ? texelFetch(u_mask_ids, px, 0).xy : uvec2(0xFFFFFFFFu);
        if (below.x != ids.y) {
            if (u_mask_strength >= 1.0) discard;
            coverage = 1.0 - u_mask_strength;
        }
    }
#endif
#ifdef HIGHLIGHT
    {
        uint id = texelFetch(u_ids, px, 0).x;
        for (int i = 0; i < kMaxHighlightRanges; ++i) {
            if (i >= u_highlight_ranges) break;
            if (id >= u_highlight_ids[i].x && id < u_highlight_ids[i].y) {
                alb.rgb = mix(alb.rgb, vec3(1.0), u_highlight_amount);
                break;
            }
        }
    }
#endif
    vec3 n = normalize(texelFetch(u_normal, px, 0).xyz * 2.0 - 1.0);
    float ao = 1.0;
#ifdef AO
    {
        // The half-resolution AO, smoothed by bilinear taps around the pixel.
        vec2 texel = 1.0 / vec2(textureSize(u_ao, 0));
        float sum = texture(u_ao, v_uv + texel * vec2(-0.75, -0.75)).r + texture(u_ao, v_uv + texel * vec2(0.75, -0.75)).r +
                    texture(u_ao, v_uv + texel * vec2(-0.75, 0.75)).r + texture(u_ao, v_uv + texel * vec2(0.75, 0.75)).r;
        ao = mix(1.0, sum / 4.0, u_ao_strength);
    }
#endif
    vec3 light = normalize(vec3(0.35, 0.5, 1.0));
    float diffuse = max(dot(n, light), 0.0);
    vec3 shaded = alb.rgb * (0.35 + 0.75 * diffuse) * ao;
    vec3 flat_colour = alb.rgb;
    o_colour = vec4(mix(shaded, flat_colour, u_flatten), alb.a * u_opacity * coverage);
}
