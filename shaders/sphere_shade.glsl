// Shared by sphere.frag (quads: the ray interpolated over the quad) and
// sprite.frag (point sprites: the ray through the pixel): ray-casts the
// sphere; writes its depth, its view-space normal, its colour, and the ids
// that masks and picking read.
in vec3 v_centre;
in vec3 v_ray;
in float v_radius;
flat in vec4 v_colour;
flat in uvec2 v_ids;

uniform mat4 u_proj;
uniform float u_near;
uniform float u_depth_flatten;  // frame::Layer::depth_flatten (under 1; at 1 the FLAT_DEPTH variant)

layout(location = 0) out vec4 o_albedo;       // rgb colour, a 1 where covered
layout(location = 1) out vec4 o_normal;       // view-space normal * 0.5 + 0.5 (depth: the depth buffer)
layout(location = 2) out uvec2 o_ids;         // element id, mask id

// Partial coverage (the strand's faded ends, the near fade) as a screen door:
// a pixel of the sphere is drawn where its coverage exceeds the pixel's
// threshold, so what lies behind shows through the rest and the depth stays
// that of the nearest opaque surface. The threshold is interleaved gradient
// noise (Jimenez 2014), not an ordered dither: a regular pattern aliases
// into stripes in the half- and quarter-resolution AO.
float dither_threshold(vec2 px) {
    return fract(52.9829189 * fract(dot(px, vec2(0.06711056, 0.00583715))));
}

void shade_sphere(vec3 rd) {
    if (v_colour.a < 1.0 && v_colour.a <= dither_threshold(floor(gl_FragCoord.xy))) discard;
    float b = dot(rd, v_centre);
    float h = b * b - dot(v_centre, v_centre) + v_radius * v_radius;
    if (h < 0.0) discard;
    float t = b - sqrt(h);
    vec3 p = rd * t;
    vec3 n = (p - v_centre) / v_radius;
    if (-p.z < u_near) {
        // The section cuts this sphere: show the flat cut face where the ray
        // meets the near plane inside the sphere.
        float tb = b + sqrt(h);
        if (-(rd * tb).z < u_near) discard;
        p = rd * (u_near * 1.0001 / -rd.z);
        n = vec3(0.0, 0.0, 1.0);
    }
#ifndef FLAT_DEPTH
    // Window depth of p: only the projection's z row matters (w = -p.z),
    // mixed with the primitive's own, the depth of the sphere's centre
    // plane, by the layer's depth flattening. FLAT_DEPTH writes none: the
    // primitive's depth stands, and the GL can test it before shading.
    float ndc = (u_proj[2][2] * p.z + u_proj[3][2]) / -p.z;
    gl_FragDepth = mix(clamp(ndc * 0.5 + 0.5, 0.0, 1.0), gl_FragCoord.z, u_depth_flatten);
#endif
    o_albedo = vec4(v_colour.rgb, 1.0);
    o_normal = vec4(n * 0.5 + 0.5, 1.0);
    o_ids = v_ids;
}
