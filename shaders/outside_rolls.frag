#version 450 core
// Drops the fragments inside either roll: the frame is cleared to the rolls' inside colour, so
// only the background around them is written. The cut lies under the rim band drawn next, so
// its pixel steps never show.
in vec4 v_color;
in vec2 v_world;
uniform vec4 rolls;  // (x, r) of roll 1, then of roll 2: centres on y = 0, radii of the cut
out vec4 frag_color;
void main() {
    vec2 a = v_world - vec2(rolls.x, 0.0), b = v_world - vec2(rolls.z, 0.0);
    if (dot(a, a) < rolls.y * rolls.y || dot(b, b) < rolls.w * rolls.w) discard;
    frag_color = v_color;
}
