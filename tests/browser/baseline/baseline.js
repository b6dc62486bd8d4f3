// One full-screen-ish triangle in WebGL2, drawn in the first animation frame; `data-frames`
// is set as the playground sets it, so the same measurement applies.
const canvas = document.getElementById("qp-canvas");
canvas.width = innerWidth;
canvas.height = innerHeight;
const gl = canvas.getContext("webgl2");
const vertex = `#version 300 es
void main() {
  vec2 corners[3] = vec2[3](vec2(-0.5, -0.5), vec2(1.5, -0.5), vec2(-0.5, 1.5));
  gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}`;
const fragment = `#version 300 es
precision mediump float;
out vec4 colour;
void main() { colour = vec4(0.9, 0.4, 0.1, 1.0); }`;
function compile(kind, source) {
  const shader = gl.createShader(kind);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  return shader;
}
const program = gl.createProgram();
gl.attachShader(program, compile(gl.VERTEX_SHADER, vertex));
gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragment));
gl.linkProgram(program);
if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
requestAnimationFrame(() => {
  gl.clearColor(0.1, 0.1, 0.12, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.useProgram(program);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  canvas.dataset.frames = "1";
  // The next animation frame: the first one has been handed to the compositor.
  requestAnimationFrame(() => {
    performance.mark("qp-second-ui");
    canvas.dataset.frames = "2";
  });
});
