#version 450 core
// 3D view: positions in metres, a normal and a colour per vertex.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
uniform mat4 view_projection;
out vec3 v_normal;
out vec4 v_color;
void main() {
    v_normal = normal;
    v_color = color;
    gl_Position = view_projection * vec4(position, 1.0);
}
