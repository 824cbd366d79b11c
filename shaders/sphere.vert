// Sphere impostors: one camera-facing quad per instance, large enough to
// hold the sphere's silhouette, or (the variant built with POINTS) one
// point sprite per sphere, the square around its silhouette, for runs whose
// spheres all fit in a sprite; the fragment shader (sphere.frag,
// sprite.frag) ray-casts the sphere. COLOUR_MIX: the variant for while the
// colouring changes (variants, not branches: llvmpipe runs both sides).
// Positions are relative to the camera (u_origin) so that precision holds
// from the whole nucleus down to atoms.
layout(location = 0) in vec4 a_sphere;   // xyz centre (nm, nucleus frame), w radius
layout(location = 1) in uvec2 a_ids;     // parent index, colour (palette index; base code; highlight bit 24)

uniform mat4 u_view;        // rotation only: camera-relative
uniform mat4 u_proj;
uniform vec3 u_origin;      // camera position, nm
uniform float u_near, u_far;
uniform uint u_index;       // block index of instance 0 of this draw
uniform uint u_id_offset;   // id = index + u_id_offset (the frame's id space)
uniform bool u_mask_parent; // mask id: the parent (else the element itself)
uniform int u_colouring;    // 0 single, 1 chromosome, 4 track: the palette (2, 3: template layers only)
uniform int u_colouring_to;
uniform float u_colour_mix;
uniform vec3 u_single;
uniform vec3 u_palette[128]; // 2 per chromosome: its colour, its alternate-locus shade
uniform uvec2 u_scope;      // [begin, end) of block indices of the scope (for the end fade)
uniform float u_fade;       // elements over which each end fades (0: none)
uniform float u_draw_alpha; // coverage of the whole draw
uniform bool u_fade_by_parent;  // the end fade counts parents (a_ids.x), not instances
uniform bool u_by_base;     // nucleotide colouring: the base code in bits 16-23 of a_ids.y (linker DNA)
uniform vec3 u_base_colours[6];  // A, C, G, T, N, histone protein
uniform float u_point_limit;    // largest sprite in pixels
uniform vec2 u_viewport;        // pixels

#include "impostor.glsl"

out vec3 v_centre;
out vec3 v_ray;
out float v_radius;
flat out vec4 v_colour;
flat out uvec2 v_ids;

vec3 colour_for(int mode, uint colour) {
    if (mode == 1 || mode == 4) return u_palette[(colour & 0xFFFFu) % 128u];
    if (mode == 2 && u_by_base) return u_base_colours[min(colour >> 16, 5u)];
    if (mode == 2) return u_base_colours[4];
    return u_single;
}

void main() {
#ifdef POINTS
    uint index = u_index + uint(gl_VertexID);  // one point per sphere, not instanced
#else
    uint index = u_index + uint(gl_InstanceID);  // a quad per instance
#endif
    uint id = index + u_id_offset;
    vec3 c = (u_view * vec4(a_sphere.xyz - u_origin, 1.0)).xyz;
    float r = a_sphere.w * near_fade_scale(c, a_sphere.w);
    v_centre = c;
    v_radius = r;
    vec3 col = colour_for(u_colouring, a_ids.y);
#ifdef COLOUR_MIX
    col = mix(col, colour_for(u_colouring_to, a_ids.y), u_colour_mix);
#endif
    if ((a_ids.y & 0x1000000u) != 0u) col = u_palette[(a_ids.y & 0xFFFFu) % 128u];  // highlighted (--highlight): at every level
    float alpha = u_draw_alpha;
    if (u_fade > 0.0) {
        uint at = u_fade_by_parent ? a_ids.x : index;
        float from_start = float(at - u_scope.x), to_end = float(u_scope.y - 1u - at);
        alpha *= smoothstep(0.0, u_fade, from_start) * smoothstep(0.0, u_fade, to_end);
    }
    v_colour = vec4(col, alpha);
    v_ids = uvec2(id, u_mask_parent ? a_ids.x : id);
    bool culled = impostor_culled(c, r, u_near, u_far) || alpha <= 0.0 || r <= 0.0;
#ifdef POINTS
    // A sphere left out is a one-pixel point off screen (see template.vert).
    vec2 centre;
    float sprite = culled ? -1.0 : point_sprite(c, r, u_proj, u_viewport, centre);
    bool drawn = sprite > 0.0 && sprite <= u_point_limit;
    gl_PointSize = drawn ? sprite : 1.0;
    gl_Position = drawn ? vec4(centre, centre_plane_ndc(c, u_proj, u_near), 1.0) : vec4(0.0, 0.0, 2.0, 1.0);
    v_ray = c;  // unused: sprite.frag casts the ray through the pixel
#else
    // A quad (triangle strip) wastes fewer fragments than a triangle: 21% of its area, not 40%.
    const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
    vec3 p = impostor_corner(c, r, corners[gl_VertexID], u_near);
    v_ray = p;
    gl_Position = u_proj * vec4(p, 1.0);
    if (culled) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#endif
}
