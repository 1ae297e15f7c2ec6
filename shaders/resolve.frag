// A multisampled picture resolved: each pixel the mean of its samples (what glBlitFramebuffer's
// resolve computes; on llvmpipe a blit costs about 5 ms more, whatever the region). Native only:
// WebGL 2 has no multisampled textures, the page resolves with the blit.
// SAMPLES is defined by the program (a constant: llvmpipe fetches at a loop counter's index lane
// by lane, at a constant one for all lanes at once).
uniform sampler2DMS picture;
out vec4 fragColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < SAMPLES; ++i) sum += texelFetch(picture, pixel, i);
    fragColor = sum / float(SAMPLES);
}
