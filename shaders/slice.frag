// Colours the slicer's data values through the scene's colour map, on the GPU, so that a map
// edit re-colours the slice at once without re-sampling the volume.
#version 330 core
in vec2 uv;
out vec4 colour;
uniform sampler2D slice;    // r: value normalised over the volume's range, g: 1 inside the box
uniform sampler2D lut;      // 1-D in x: rgb = colour map, a = opacity map, over the same range
uniform vec3 outside;       // colour where the plane leaves the data box
uniform float lut_texels;   // the LUT's width, to sample texel centres at 0 and 1
void main() {
    vec2 s = texture(slice, uv).rg;
    float x = (s.r * (lut_texels - 1.0) + 0.5) / lut_texels;
    vec3 mapped = texture(lut, vec2(x, 0.5)).rgb;
    // Bilinear filtering blends the box edge: fade to the outside colour rather than to black.
    colour = vec4(mix(outside, mapped, clamp(s.g, 0.0, 1.0)), 1.0);
}
