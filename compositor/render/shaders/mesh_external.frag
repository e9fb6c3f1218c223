#version 100
#extension GL_OES_EGL_image_external : require
// As mesh.frag, for buffers imported as external images (some dmabuf formats).
precision mediump float;
uniform samplerExternalOES tex;
uniform float opaque;
varying vec2 texcoord;

void main() {
    if (texcoord.x < 0.0 || texcoord.y < 0.0 || texcoord.x > 1.0 || texcoord.y > 1.0) discard;
    vec4 c = texture2D(tex, texcoord);
    gl_FragColor = mix(c, vec4(c.rgb, 1.0), opaque);
}
