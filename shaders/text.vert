#version 450 core
// Glyph quads in pixel coordinates, sampled from a one-channel FreeType atlas.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
uniform mat4 transform;
out vec2 v_uv;
out vec4 v_color;
void main() {
    v_uv = uv;
    v_color = color;
    gl_Position = transform * vec4(position, 0.0, 1.0);
}
