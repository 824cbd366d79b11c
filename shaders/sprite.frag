// Ray-casts the sphere of a point sprite (template.vert or sphere.vert built with POINTS): a
// sprite has one vertex, so the view ray is made from the pixel itself.
#include "sphere_shade.glsl"

uniform vec2 u_viewport;  // pixels

void main() {
    vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
    shade_sphere(normalize(vec3((ndc.x + u_proj[2][0]) / u_proj[0][0], (ndc.y + u_proj[2][1]) / u_proj[1][1], -1.0)));
}
