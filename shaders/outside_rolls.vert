#version 450 core
// The side view's background: a quad over the view in world coordinates (outside_rolls.frag).
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;
uniform mat4 transform;
out vec4 v_color;
out vec2 v_world;
void main() {
    v_color = color;
    v_world = position;
    gl_Position = transform * vec4(position, 0.0, 1.0);
}
