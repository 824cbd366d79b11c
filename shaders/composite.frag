// Shades one layer and blends it over what is drawn: 3D (diffuse light and
// SSAO) mixed with flat by the flattening, and the mask that keeps the layer
// inside its parents' screen area in the layer below.
in vec2 v_uv;
uniform sampler2D u_albedo;
uniform sampler2D u_normal;
uniform sampler2D u_ao;
uniform usampler2D u_ids;
uniform usampler2D u_mask_ids;   // ids of the mask layer
uniform bool u_use_ao;
uniform bool u_masked;
uniform float u_flatten;
uniform float u_opacity;
uniform float u_ao_strength;
out vec4 o_colour;

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 alb = texelFetch(u_albedo, px, 0);
    bool covered = alb.a > 0.0;
    if (!covered) discard;
    if (u_masked) {
        uvec2 ids = texelFetch(u_ids, px, 0).xy;
        uvec2 below = texelFetch(u_mask_ids, px, 0).xy;
        if (below.x != ids.y) discard;
    }
    vec3 n = normalize(texelFetch(u_normal, px, 0).xyz * 2.0 - 1.0);
    float ao = 1.0;
    if (u_use_ao) {
        // The half-resolution AO, smoothed by bilinear taps around the pixel.
        vec2 texel = 1.0 / vec2(textureSize(u_ao, 0));
        float sum = texture(u_ao, v_uv + texel * vec2(-0.75, -0.75)).r + texture(u_ao, v_uv + texel * vec2(0.75, -0.75)).r +
                    texture(u_ao, v_uv + texel * vec2(-0.75, 0.75)).r + texture(u_ao, v_uv + texel * vec2(0.75, 0.75)).r;
        ao = mix(1.0, sum / 4.0, u_ao_strength);
    }
    vec3 light = normalize(vec3(0.35, 0.5, 1.0));
    float diffuse = max(dot(n, light), 0.0);
    vec3 shaded = alb.rgb * (0.35 + 0.75 * diffuse) * ao;
    vec3 flat_colour = alb.rgb;
    o_colour = vec4(mix(shaded, flat_colour, u_flatten), alb.a * u_opacity);
}
