#pragma once
// The scene renderer's GLSL programs (OpenGL 3.3 core), each a vertex and a fragment shader:
// - scene: obstacles, lattice states and the ground, lit by one key light with shadow-map lookups,
//   a fading ground grid, lattice lines and strain colours (u_mode 0 obstacle, 1 lattice,
//   2 ground);
// - depth: the shadow map, depth only, from the light;
// - background: one full-screen triangle, a vertical gradient that writes alpha 1.
// Kept apart from the C++ so that a shader change reads as one.

namespace defvol::render::shaders {

inline constexpr const char* kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
layout(location = 3) in vec2 a_grid;
uniform mat4 u_view_projection;
uniform mat4 u_light_matrix;
uniform float u_normal_offset;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_colour;
out vec2 v_grid;
out vec4 v_light;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_colour = a_colour;
  v_grid = a_grid;
  v_light = u_light_matrix * vec4(a_position + u_normal_offset * a_normal, 1.0);
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

// Modes: 0 obstacle, 1 lattice (lines along its springs), 2 ground (grid, fading out).
inline constexpr const char* kSceneFragment = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec3 v_colour;
in vec2 v_grid;
in vec4 v_light;
uniform int u_mode;
uniform vec3 u_eye;
uniform vec3 u_light_dir;
uniform float u_opacity;
uniform int u_lines;
uniform int u_shadows;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;
uniform float u_grid;
uniform vec3 u_ground_centre;
uniform float u_ground_fade0;
uniform float u_ground_fade1;
uniform float u_ground_band;
out vec4 o_colour;

vec3 toLinear(vec3 c) { return c * c; }  // gamma 2: close to sRGB, and cheap

float gridLine(vec2 p, float width) {
  vec2 d = abs(fract(p - 0.5) - 0.5) / max(fwidth(p), vec2(1e-5));
  return 1.0 - clamp(min(d.x, d.y) - width + 1.0, 0.0, 1.0);
}

float lit() {
  if (u_shadows == 0) return 1.0;
  vec3 p = v_light.xyz / v_light.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  // One bilinear comparison: a 2x2 percentage-closer filter (softer edges cost 4x the lookups,
  // and the lookups are most of llvmpipe's time for this shader).
  return textureLod(u_shadow_map, p, 0.0);
}

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_position);
  vec3 base = toLinear(v_colour);
  float alpha = u_opacity;
  float shininess = 40.0, specular = 0.18;
  if (u_mode == 1 && u_lines != 0) {
    base *= 1.0 - 0.45 * gridLine(v_grid, 0.6);
    specular = 0.3;
  }
  if (u_mode == 0 && n.z > 0.95 && abs(v_position.z - u_ground_centre.z) < u_ground_band) {
    vec2 g = v_position.xy / u_grid;
    base *= 1.0 - 0.18 * gridLine(g, 0.5) - 0.12 * gridLine(g / 5.0, 0.8);
  }
  if (u_mode == 2) {
    vec2 g = v_position.xy / u_grid;
    base *= 1.0 - 0.22 * gridLine(g, 0.5) - 0.18 * gridLine(g / 5.0, 0.8);
    float r = length(v_position.xy - u_ground_centre.xy);
    alpha *= 1.0 - smoothstep(u_ground_fade0, u_ground_fade1, r);
    specular = 0.0;
  }
  float ndl = max(dot(n, u_light_dir), 0.0);
  float shadow = ndl > 0.0 ? lit() : 1.0;
  vec3 sky = vec3(0.60, 0.66, 0.76), bounce = vec3(0.34, 0.32, 0.30);
  vec3 ambient = mix(bounce, sky, 0.5 + 0.5 * n.z);
  float spec = 0.0;
  if (specular > 0.0 && ndl > 0.0) {
    vec3 h = normalize(u_light_dir + v);
    spec = specular * pow(max(dot(n, h), 0.0), shininess) * ndl;
  }
  vec3 key = vec3(1.0, 0.97, 0.92) * 1.1;
  vec3 c = base * (0.55 * ambient + key * ndl * mix(0.25, 1.0, shadow)) + spec * shadow;
  // A soft shoulder instead of clipping: lit faces keep their colour and lines.
  vec3 over = max(c - 0.75, 0.0);
  c = min(c, 0.75) + 0.25 * (1.0 - exp(-over / 0.25));
  o_colour = vec4(sqrt(c), alpha);
}
)";

inline constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_matrix;
void main() { gl_Position = u_light_matrix * vec4(a_position, 1.0); }
)";

inline constexpr const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

inline constexpr const char* kBackgroundVertex = R"(#version 330 core
out float v_height;
void main() {
  vec2 p = vec2((gl_VertexID & 1) * 4.0 - 1.0, (gl_VertexID & 2) * 2.0 - 1.0);
  v_height = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

inline constexpr const char* kBackgroundFragment = R"(#version 330 core
in float v_height;
out vec4 o_colour;
void main() {
  vec3 top = vec3(0.83, 0.87, 0.93), bottom = vec3(0.98, 0.98, 0.99);
  o_colour = vec4(mix(bottom, top, clamp(v_height, 0.0, 1.0)), 1.0);
}
)";

}  // namespace defvol::render::shaders
