// Shared by sphere.vert and template.vert (pulled in by `#include`, which
// the shader loader expands): the camera-facing quad around a sphere, or the
// point sprite that holds its silhouette.

// View-space position of one corner (each of x, y is -1 or 1) of the quad
// around the sphere with view-space centre c and radius r. The quad lies in
// the plane through the centre, large enough for the perspective silhouette;
// a sphere cut by the near plane (the section) has its quad pushed behind
// that plane by scaling about the eye, which keeps its footprint on screen.
vec3 impostor_corner(vec3 c, float r, vec2 corner, float near_plane) {
    vec3 to_cam = normalize(-c);
    vec3 right = normalize(cross(abs(to_cam.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0), to_cam));
    vec3 up = cross(to_cam, right);
    float d = length(c);
    float grow = d > r ? d / sqrt(max(d * d - r * r, 1e-12)) : 1.0;
    float k = r * grow * 1.02;
    float zmin = 1e30;
    for (int i = 0; i < 4; ++i) {
        vec2 q = vec2((i & 1) == 1 ? 1.0 : -1.0, i >= 2 ? 1.0 : -1.0);
        zmin = min(zmin, -(c + (right * q.x + up * q.y) * k).z);
    }
    vec3 p = c + (right * corner.x + up * corner.y) * k;
    return p * max(1.0, near_plane * 1.001 / max(zmin, 1e-9));
}

// The near fade (frame::View::near_fade_nm): spheres shrink away as they
// near the eye, to nothing where their nearest point is nearer than x, full
// size from y on. Shrinking, not transparency: no screen-door noise over
// the large areas near spheres cover, and the depth stays exact.
uniform vec2 u_near_fade;
float near_fade_scale(vec3 c, float r) {
    if (u_near_fade.y <= 0.0) return 1.0;
    return smoothstep(u_near_fade.x, u_near_fade.y, length(c) - r);
}

// Not drawn: spheres wholly in front of the near plane or behind the far
// plane (outside the section), and spheres around the camera.
bool impostor_culled(vec3 c, float r, float near_plane, float far_plane) {
    return -c.z + r < near_plane || -c.z - r > far_plane || length(c) <= r * 1.001;
}

// The normalised device depth of the plane through a sphere's centre c
// (view space), kept behind the near plane and in front of the far one: a
// point sprite's depth, which a flattened layer keeps (sphere_shade.glsl).
// A quad's own depth is that of its plane, through the centre too.
float centre_plane_ndc(vec3 c, mat4 proj, float near_plane) {
    float z = min(c.z, -near_plane * 1.001);
    return min((proj[2][2] * z + proj[3][2]) / -z, 0.99999);
}

// A sphere as one point sprite: one vertex, not six, and one primitive to
// set up, which is what llvmpipe spends its time on when spheres are a few
// pixels wide. The sprite is the square around the sphere's perspective
// silhouette: per axis, the tangents from the eye in the plane of that axis
// and the view axis bound it. GL drops a point whose centre is outside the
// viewport, so a sprite crossing the edge is centred just inside and grown
// to still cover the silhouette. Returns the sprite's side in pixels (1e30
// for a sphere not wholly in front of the eye: drawn as a quad; -1 for one
// off screen or between pixel centres: not drawn) and its centre in normalised device coordinates.
float point_sprite(vec3 c, float r, mat4 proj, vec2 viewport, out vec2 centre) {
    vec2 lo, hi;
    float d = -c.z;
    centre = vec2(0.0);
    for (int k = 0; k < 2; ++k) {
        float a = k == 0 ? c.x : c.y;
        float t = sqrt(max(a * a + d * d - r * r, 0.0));
        float den0 = d * t + r * a, den1 = d * t - r * a;
        if (t <= 0.0 || den0 <= 0.0 || den1 <= 0.0) return 1e30;
        float s = k == 0 ? proj[0][0] : proj[1][1];
        float l0 = (a * t - r * d) / den0 * s, l1 = (a * t + r * d) / den1 * s;
        if (k == 0) { lo.x = l0; hi.x = l1; } else { lo.y = l0; hi.y = l1; }
    }
    if (any(lessThan(hi, vec2(-1.0))) || any(greaterThan(lo, vec2(1.0)))) return -1.0;  // off screen
    // No pixel centre inside the silhouette's box: nothing to draw (a quad
    // that small covers no sample; a sprite would still shade one pixel).
    vec2 lo_px = (lo * 0.5 + 0.5) * viewport - 0.5, hi_px = (hi * 0.5 + 0.5) * viewport - 0.5;
    if (any(lessThan(floor(hi_px), ceil(lo_px)))) return -1.0;
    vec2 inside = 1.0 - 1.0 / viewport;  // a pixel in from the edge
    centre = clamp(0.5 * (lo + hi), -inside, inside);
    vec2 half_px = max(hi - centre, centre - lo) * 0.5 * viewport;
    return 2.0 * max(half_px.x, half_px.y) * 1.02 + 0.25;  // as snug as the quads: small sprites are mostly margin
}
