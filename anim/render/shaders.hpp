#pragma once
// GLSL 3.30 core sources of the renderer's passes.
//
// llvmpipe (the software rasteriser behind OSMesa) pays for every uniform a fragment shader
// reads, per fragment; so the fragment shaders read none: the lights and background are
// compile-time constants (a "#define" prelude made from the RenderOptions), and what changes per
// draw (material, fill light, eye) arrives as flat or interpolated vertex outputs.

namespace taskanim::render::shaders {

// Prelude defines: SHADOWS (0/1), GROUND (0/1), TEXTURED (0/1), SHADOW_TEXEL, KEY_DIRECTION, KEY_COLOUR,
// FILL_COLOUR, RIM_COLOUR, SKY, GROUND_AMBIENT (vec3 expressions, linear light).
inline constexpr const char* kSceneVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#if TEXTURED
layout(location = 2) in vec2 a_uv;
out vec2 v_uv;
#endif
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
uniform mat4 u_light_matrix;
uniform vec3 u_eye;
uniform vec4 u_colour;    // linear rgb, alpha
uniform vec3 u_material;  // specular, shininess, emissive
uniform float u_two_sided;  // 1: back faces are drawn and lit from their side
uniform vec3 u_fill_direction;
uniform vec3 u_ground;    // centre x, y and radius (ground pass)
out vec3 v_normal;
out vec3 v_view;
out vec3 v_light;
out vec2 v_ground;
flat out vec3 v_colour;
flat out vec3 v_material;
flat out vec3 v_fill;
flat out float v_two_sided;
flat out float v_alpha;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_normal = u_normal_matrix * a_normal;
  v_view = u_eye - world.xyz;
  v_light = (u_light_matrix * world).xyz * 0.5 + 0.5;  // orthographic: w = 1
  v_ground = (world.xy - u_ground.xy) / u_ground.z;
  v_colour = u_colour.rgb;
  v_material = u_material;
  v_fill = u_fill_direction;
  v_two_sided = u_two_sided;
  v_alpha = u_colour.a;
#if TEXTURED
  v_uv = a_uv;
#endif
  gl_Position = u_view_projection * world;
}
)";

// Lighting in linear light. The colour target holds sqrt(linear colour) premultiplied by
// coverage alpha; the resolve pass squares each sample back to linear light, averages, puts the
// background behind and encodes sRGB exactly.
inline constexpr const char* kSceneFragment = R"(
in vec3 v_normal;
in vec3 v_view;
in vec3 v_light;
in vec2 v_ground;
flat in vec3 v_colour;
flat in vec3 v_material;
flat in vec3 v_fill;
flat in float v_two_sided;
flat in float v_alpha;
#if TEXTURED
in vec2 v_uv;
uniform sampler2D u_texture;  // sRGB texels, read back in linear light
#endif
#if SHADOWS
uniform sampler2DShadow u_shadow_map;
#endif
out vec4 o_colour;

float keyVisibility(vec3 n) {
#if SHADOWS
  vec3 p = v_light;
  if (p.z >= 1.0 || any(lessThan(p.xy, vec2(0.0))) || any(greaterThan(p.xy, vec2(1.0)))) return 1.0;
  float slope = clamp(1.0 - dot(n, KEY_DIRECTION), 0.0, 1.0);
  float bias = SHADOW_TEXEL * (0.6 + 2.0 * slope);
  return texture(u_shadow_map, vec3(p.xy, p.z - bias));
#else
  return 1.0;
#endif
}

#if GROUND
// The ground is flat and matte: its normal is +z, so everything but the shadow and the fade to
// the background is constant over it.
void main() {
  vec3 n = vec3(0.0, 0.0, 1.0);
  float nk = max(KEY_DIRECTION.z, 0.0);
  vec3 colour = v_colour * (SKY + keyVisibility(n) * nk * KEY_COLOUR + FILL_COLOUR * max(v_fill.z, 0.0));
  float alpha = 1.0 - smoothstep(0.35, 1.0, length(v_ground));
  o_colour = vec4(sqrt(clamp(colour, 0.0, 1.0) * alpha), alpha);
}
#else
void main() {
  vec3 base = v_colour;
#if TEXTURED
  base *= texture(u_texture, v_uv).rgb;
#endif
  float specular = v_material.x, shininess = v_material.y, emissive = v_material.z;
  vec3 n = normalize(v_normal);
  if (v_two_sided > 0.5 && !gl_FrontFacing) n = -n;
  vec3 v = normalize(v_view);
  float ambient_mix = n.z * 0.5 + 0.5;
  vec3 colour = mix(GROUND_AMBIENT, SKY, ambient_mix) * base;
  float nk = dot(n, KEY_DIRECTION);
  if (nk > 0.0) {
    vec3 h = normalize(KEY_DIRECTION + v);
    // Blinn-Phong lobe pow(n.h, s) in its spherical-Gaussian form exp2(s (n.h - 1) / ln 2),
    // normalised so that sharper highlights are brighter.
    float spec = specular * exp2(shininess * 1.4427 * (dot(n, h) - 1.0)) * (shininess + 8.0) / 32.0;
    colour += keyVisibility(n) * nk * KEY_COLOUR * (base + spec);
  }
  colour += FILL_COLOUR * max(dot(n, v_fill), 0.0) * base;
  float r = 1.0 - max(dot(n, v), 0.0);
  colour += RIM_COLOUR * (r * r * r) * (0.35 + 0.65 * ambient_mix) * mix(base, vec3(1.0), 0.5);
  colour = mix(colour, base, emissive);
  // Premultiplied by the material's opacity (1 but for translucent overlays).
  o_colour = vec4(sqrt(clamp(colour, 0.0, 1.0)) * v_alpha, v_alpha);
}
#endif
)";

inline constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_model;
void main() { gl_Position = u_light_model * vec4(a_position, 1.0); }
)";

inline constexpr const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

inline constexpr const char* kFullscreenVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

// Resolve: average the samples in linear light, put the background gradient behind them
// (coverage alpha) and encode sRGB (IEC 61966-2-1). Prelude: SAMPLES, BACKGROUND_TOP,
// BACKGROUND_BOTTOM (linear vec3), VIEWPORT_HEIGHT.
inline constexpr const char* kResolveFragment = R"(
#if SAMPLES > 1
uniform sampler2DMS u_scene;
#else
uniform sampler2D u_scene;
#endif
out vec4 o_colour;
vec3 encode(vec3 l) {
  l = clamp(l, 0.0, 1.0);
  return mix(l * 12.92, 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), l));
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
#if SAMPLES > 1
  for (int i = 0; i < SAMPLES; ++i) {
    vec4 s = texelFetch(u_scene, p, i);
    sum += vec4(s.rgb * s.rgb, s.a);
  }
  sum /= float(SAMPLES);
#else
  vec4 s = texelFetch(u_scene, p, 0);
  sum = vec4(s.rgb * s.rgb, s.a);
#endif
  // Rows are drawn top first (see Renderer::render), so y grows downwards here.
  vec3 background = mix(BACKGROUND_TOP, BACKGROUND_BOTTOM, gl_FragCoord.y / VIEWPORT_HEIGHT);
  o_colour = vec4(encode(sum.rgb + background * (1.0 - sum.a)), 1.0);
}
)";

}  // namespace taskanim::render::shaders
