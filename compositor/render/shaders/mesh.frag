#version 100
// Samples one surface; the parts of the mesh outside that surface show what lies beneath.
precision mediump float;
uniform sampler2D tex;
uniform float opaque; // 1 for formats without alpha
varying vec2 texcoord;

void main() {
    if (texcoord.x < 0.0 || texcoord.y < 0.0 || texcoord.x > 1.0 || texcoord.y > 1.0) discard;
    vec4 c = texture2D(tex, texcoord);
    gl_FragColor = mix(c, vec4(c.rgb, 1.0), opaque);
}
