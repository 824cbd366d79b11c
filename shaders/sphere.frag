// Ray-casts the sphere of a camera-facing quad (sphere.vert, template.vert):
// the view ray is interpolated over the quad.
#include "sphere_shade.glsl"

void main() { shade_sphere(normalize(v_ray)); }
