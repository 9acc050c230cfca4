#version 450 core
// 2D geometry in world or pixel coordinates with a colour per vertex.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;
uniform mat4 transform;
out vec4 v_color;
void main() {
    v_color = color;
    gl_Position = transform * vec4(position, 0.0, 1.0);
}
