// A triangle over the whole viewport (the scissor keeps the region): a multisampled picture's
// resolve, without vertex data.
void main() {
    vec2 corner = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
    gl_Position = vec4(corner, 0.0, 1.0);
}
