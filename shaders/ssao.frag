// Screen-space ambient occlusion from the layer's normals and linear depth:
// hemisphere samples around each pixel's surface point, a per-pixel rotation
// from a hash (no noise texture), range-checked so that distant depth gaps
// do not darken.
in vec2 v_uv;
uniform sampler2D u_normal;
uniform sampler2D u_depth;   // the layer's depth buffer
uniform vec2 u_near_far;
uniform mat4 u_proj;
uniform vec2 u_tan_half;  // tan(fov/2) * aspect, tan(fov/2)
uniform float u_radius;   // nm
uniform int u_samples;
uniform vec4 u_valid;     // uv rectangle (min xy, max xy) this frame drew: outside it, nothing
out float o_ao;

bool outside(vec2 uv) { return any(lessThan(uv, u_valid.xy)) || any(greaterThan(uv, u_valid.zw)); }

vec3 view_pos(vec2 uv, float depth) { return vec3((uv * 2.0 - 1.0) * u_tan_half * depth, -depth); }
// Linear depth (nm) from the depth buffer; 0 where nothing was drawn.
float linear_depth(vec2 uv) {
    float z = texture(u_depth, uv).r;
    if (z >= 1.0) return 0.0;
    float n = u_near_far.x, f = u_near_far.y;
    return 2.0 * n * f / (f + n - (z * 2.0 - 1.0) * (f - n));
}
float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }

void main() {
    float depth = outside(v_uv) ? 0.0 : linear_depth(v_uv);
    if (depth <= 0.0) { o_ao = 1.0; return; }
    vec3 p = view_pos(v_uv, depth);
    vec3 n = normalize(texture(u_normal, v_uv).xyz * 2.0 - 1.0);
    float a = hash(gl_FragCoord.xy) * 6.2831853;
    vec3 rv = vec3(cos(a), sin(a), 0.0);
    vec3 t = normalize(rv - n * dot(rv, n));
    vec3 bt = cross(n, t);
    float occ = 0.0;
    for (int i = 0; i < u_samples; ++i) {
        float fi = float(i) + 0.5;
        float z = fi / float(u_samples);                 // spread over the hemisphere
        float phi = fi * 2.39996323;                      // golden angle
        float s = sqrt(1.0 - z * z);
        vec3 dir = vec3(cos(phi) * s, sin(phi) * s, z);
        float scale = mix(0.1, 1.0, (fi / float(u_samples)) * (fi / float(u_samples)));
        vec3 q = p + (t * dir.x + bt * dir.y + n * dir.z) * u_radius * scale;
        // Projection of q without the matrix (cheaper per sample on a CPU rasteriser).
        vec2 uv = q.xy / (-q.z * u_tan_half) * 0.5 + 0.5;
        if (outside(uv)) continue;
        float d = linear_depth(uv);
        if (d <= 0.0) continue;
        float range = smoothstep(0.0, 1.0, u_radius / abs(-q.z - d + 1e-6));
        occ += (d < -q.z - 0.02 * u_radius ? 1.0 : 0.0) * range;
    }
    o_ao = 1.0 - occ / float(u_samples);
}
