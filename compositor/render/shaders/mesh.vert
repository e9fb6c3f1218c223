#version 100
// A warped bubble's mesh: output positions through the output's projection, content
// coordinates turned into the texture coordinates of one surface of the bubble.
uniform mat3 projection;
uniform vec2 surface_origin;   // content coordinates of the surface's corner
uniform vec2 surface_inv_size; // 1 / surface size in content pixels
attribute vec2 position;       // output pixels
attribute vec2 content;        // content pixels
varying vec2 texcoord;

void main() {
    vec3 p = projection * vec3(position, 1.0);
    gl_Position = vec4(p.xy, 0.0, 1.0);
    texcoord = (content - surface_origin) * surface_inv_size;
}
