// One outline around a layer's whole shape (the nucleus level): the
// pixels where coverage changes, drawn over the composited layer.
in vec2 v_uv;
uniform sampler2D u_albedo;
uniform vec3 u_outline_colour;
uniform float u_opacity;
out vec4 o_colour;

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u_albedo, 0);
    bool covered = texelFetch(u_albedo, px, 0).a > 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 q = clamp(px + ivec2(dx, dy), ivec2(0), size - 1);
            if ((texelFetch(u_albedo, q, 0).a > 0.0) != covered) {
                o_colour = vec4(u_outline_colour, u_opacity);
                return;
            }
        }
    discard;
}
