// Shared by sphere.vert and template.vert (pulled in by `#include`, which
// the shader loader expands): the camera-facing quad around a sphere.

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
