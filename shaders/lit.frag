#version 450 core
// Two-sided Lambert with an ambient floor: the web sheet is seen from both sides.
in vec3 v_normal;
in vec4 v_color;
uniform vec3 light_dir;
out vec4 frag_color;
void main() {
    float diffuse = abs(dot(normalize(v_normal), normalize(light_dir)));
    frag_color = vec4(v_color.rgb * (0.35 + 0.65 * diffuse), v_color.a);
}
