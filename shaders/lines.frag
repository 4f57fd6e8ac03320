#version 330 core
// The segment's colour as given, unblended, so tests can find it on screen.
flat in vec4 v_colour;
out vec4 frag_colour;

void main() { frag_colour = v_colour; }
