// Two-level instancing: one instance per nucleosome (its position and
// orientation), and per instance every sphere of the nucleosome template
// (nucleotides or atoms), fetched from a texture by gl_VertexID: a point
// sprite per sphere (the program variant built with POINTS), or six
// vertices (two triangles) for the spheres too large or too small for a
// sprite. The fragment stage is sprite.frag for sprites, sphere.frag for
// quads. Variants, not uniform branches: llvmpipe runs both sides of a
// branch for every vertex (docs/BENCHMARKS.md); COLOUR_MIX is built only
// while the colouring changes.
layout(location = 0) in vec3 a_pos;      // nucleosome centre, nm
layout(location = 1) in vec3 a_rot0;     // rows of the template-to-world rotation
layout(location = 2) in vec3 a_rot1;
layout(location = 3) in vec3 a_rot2;
layout(location = 4) in uvec2 a_ids;     // nucleosome index, colour (palette index; highlight bit 24)

uniform sampler2D u_template;  // per block of kTableColumns items, row 0: xyz (nm, template frame), radius; row 1: element colour, nucleotide, base
const int kTableColumns = 2048;  // template_pass.cpp's kTableColumns
uniform sampler2D u_bases;     // base code / 255 per (nucleotide, nucleosome of the scope): reference or template
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec3 u_origin;
uniform float u_near, u_far;
uniform int u_mask_mode;      // 0: the nucleosome, 1: the sphere's nucleotide
uniform uint u_items;         // spheres per nucleosome in this template
uniform uint u_parent_items;  // spheres per nucleosome of the nucleotide layer (for mask mode 1)
uniform uint u_parent_nucleotides;  // nucleotides of the template (its chain cores follow them)
uniform uint u_id_base;       // id of item 0 of the scope's first nucleosome
uniform vec3 u_histone_colours[4];  // protein chains by index mod 4
uniform float u_histone_alpha;      // coverage of the histone spheres
uniform int u_colouring;      // 0 single, 1 chromosome, 2 nucleotide, 3 element, 4 track (the palette, as 1)
uniform int u_colouring_to;
uniform float u_colour_mix;
uniform vec3 u_single;
uniform vec3 u_palette[128];     // 2 per chromosome: its colour, its alternate-locus shade
uniform vec3 u_base_colours[6];  // A, C, G, T, N, histone protein
uniform vec3 u_element_colours[7];  // C, N, O, P, S, other, the DNA's atoms averaged (nucleotides standing in for atoms)
uniform uvec2 u_scope;        // nucleosome range of the layer (end fade, local ids)
uniform float u_fade;         // nucleosomes over which each end fades
uniform float u_radius_scale;
uniform float u_point_limit;   // largest sprite in pixels; 0: no point draw, every sphere a quad
uniform vec2 u_viewport;       // pixels

#include "impostor.glsl"

#ifdef OCCLUSION_TEST
// Occlusion phases (frame::TemplateDraw::occlusion_phases), in the program
// variant built with OCCLUSION_TEST (the test costs every vertex, tested or
// not: llvmpipe runs both sides of a branch): the max-depth pyramid of what
// the layer holds before this phase (render/depth_pyramid.hpp), its levels
// side by side in one texture.
uniform highp usampler2D u_occlusion;
uniform int u_occlusion_levels;
uniform ivec2 u_occlusion_size;  // texels of level 0 (a multiple of the top level's 2^(levels - 1))
const float kOcclusionBlockPx = 4.0;  // DepthPyramid::kBlockPx

// Whether a sphere cannot pass the depth test at any pixel: its nearest
// point lies behind the farthest depth of every pyramid texel that its
// square (the point sprite's, which holds its silhouette) touches, read at
// the level where that square spans at most two texels a side.
// side, centre: the sphere's point sprite (point_sprite), made once for the test and the draw.
bool occluded(vec3 c, float r, float side, vec2 centre) {
    float z = c.z + r;  // view depth of the nearest point (negative in front of the eye)
    if (-z <= u_near || side <= 0.0 || side >= 1e29) return false;
    int level = int(ceil(log2(max(side / kOcclusionBlockPx, 1.0))));
    if (level >= u_occlusion_levels) return false;
    float block = kOcclusionBlockPx * exp2(float(level));
    vec2 px = (centre * 0.5 + 0.5) * u_viewport;
    ivec2 top = (u_occlusion_size >> level) - 1;
    ivec2 at = level == 0 ? ivec2(0) : ivec2(u_occlusion_size.x, u_occlusion_size.y - (u_occlusion_size.y >> max(level - 1, 0)));
    ivec2 a = at + clamp(ivec2(floor((px - 0.5 * side) / block)), ivec2(0), top);
    ivec2 b = at + clamp(ivec2(floor((px + 0.5 * side) / block)), ivec2(0), top);
    float far_depth = max(max(uintBitsToFloat(texelFetch(u_occlusion, a, 0).r), uintBitsToFloat(texelFetch(u_occlusion, ivec2(b.x, a.y), 0).r)),
                          max(uintBitsToFloat(texelFetch(u_occlusion, ivec2(a.x, b.y), 0).r), uintBitsToFloat(texelFetch(u_occlusion, b, 0).r)));
    float near_depth = ((u_proj[2][2] * z + u_proj[3][2]) / -z) * 0.5 + 0.5;
    return near_depth > far_depth + 1e-6;
}
#endif

out vec3 v_centre;
out vec3 v_ray;
out float v_radius;
flat out vec4 v_colour;
flat out uvec2 v_ids;

vec3 colour_for(int mode, uint chrom, int element, int base) {
    if (mode == 1 || mode == 4) return u_palette[(chrom & 0xFFFFu) % 128u];
    if (mode == 2) return u_base_colours[clamp(base, 0, 5)];
    if (mode == 3) return u_element_colours[clamp(element, 0, 6)];
    return u_single;
}

void main() {
#ifdef POINTS
    int item = gl_VertexID;
#else
    int item = gl_VertexID / 6;
#endif
    ivec2 at = ivec2(item % kTableColumns, 2 * (item / kTableColumns));
    vec4 t0 = texelFetch(u_template, at, 0);
    vec4 t1 = texelFetch(u_template, at + ivec2(0, 1), 0);
    mat3 rot = transpose(mat3(a_rot0, a_rot1, a_rot2));
    vec3 world = a_pos + rot * t0.xyz;
    vec3 c = (u_view * vec4(world - u_origin, 1.0)).xyz;
    float r = t0.w * u_radius_scale;
    r *= near_fade_scale(c, r);
    v_centre = c;
    v_radius = r;
    int element = int(t1.x + 0.5);
    bool protein = t1.y < 0.0;
    int chain = protein ? int(-t1.y + 0.5) - 1 : 0;  // histone protein: t1.y = -(1 + chain)
    vec3 col;
    float alpha = 1.0;
    if (protein) {
        col = u_histone_colours[chain % 4];  // protein colours at every level
        alpha = u_histone_alpha;
    } else {
        int base = int(texelFetch(u_bases, ivec2(int(t1.y + 0.5), int(a_ids.x - u_scope.x)), 0).r * 255.0 + 0.5);
        col = colour_for(u_colouring, a_ids.y, element, base);
#ifdef COLOUR_MIX
        col = mix(col, colour_for(u_colouring_to, a_ids.y, element, base), u_colour_mix);
#endif
    }
    if (!protein && (a_ids.y & 0x1000000u) != 0u) col = u_palette[(a_ids.y & 0xFFFFu) % 128u];  // highlighted (--highlight): at every level
    if (u_fade > 0.0) {
        float from_start = float(a_ids.x - u_scope.x), to_end = float(u_scope.y - 1u - a_ids.x);
        alpha *= smoothstep(0.0, u_fade, from_start) * smoothstep(0.0, u_fade, to_end);
    }
    v_colour = vec4(col, alpha);
    uint local_nuc = a_ids.x - u_scope.x;
    uint own = u_id_base + local_nuc * u_items + uint(item);
    // The mask id of an atom: its nucleotide, or its chain's core, in the nucleotide layer.
    uint nucleotide = local_nuc * u_parent_items + (protein ? u_parent_nucleotides + uint(chain) : uint(t1.y + 0.5));
    v_ids = uvec2(own, u_mask_mode == 1 ? nucleotide : a_ids.x);
    bool culled = impostor_culled(c, r, u_near, u_far) || alpha <= 0.0 || r <= 0.0;
    vec2 sprite_centre = vec2(0.0);
    float sprite = point_sprite(c, r, u_proj, u_viewport, sprite_centre);
#ifdef OCCLUSION_TEST
    culled = culled || occluded(c, r, sprite, sprite_centre);
#endif
#ifdef POINTS
    // A point left out is a one-pixel point off screen: clipping may
    // keep a wide point whose square reaches into the viewport.
    bool drawn = !culled && sprite > 0.0 && sprite <= u_point_limit;
    gl_PointSize = drawn ? sprite : 1.0;
    gl_Position = drawn ? vec4(sprite_centre, centre_plane_ndc(c, u_proj, u_near), 1.0) : vec4(0.0, 0.0, 2.0, 1.0);
    v_ray = c;  // unused: sprite.frag casts the ray through the pixel
#else
    // After a point draw: only what it left out (a pixel of overlap, drawn
    // twice alike, so that rounding can leave no sphere out).
    if (u_point_limit > 0.0 && sprite <= u_point_limit - 1.0) culled = true;
    int corner_index = gl_VertexID % 6;
    const vec2 corners[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(-1.0, 1.0), vec2(1.0, -1.0), vec2(1.0, 1.0));
    vec3 p = impostor_corner(c, r, corners[corner_index], u_near);
    v_ray = p;
    gl_Position = u_proj * vec4(p, 1.0);
    if (culled) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#endif
}
