// The slicer quad: a full-viewport triangle strip whose texture coordinates span the slice.
#version 330 core
out vec2 uv;
void main() {
    // Vertex i of the strip: (0,0) (1,0) (0,1) (1,1); row 0 of the slice image is at the top.
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    uv = vec2(corner.x, 1.0 - corner.y);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
