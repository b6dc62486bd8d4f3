// What presenting a frame costs the browser, without eframe or wgpu: every animation frame
// clears the window-sized canvas (`?m=clear`), or clears an offscreen renderbuffer and copies
// it to the canvas with blitFramebuffer, upside down as wgpu's WebGL2 backend presents
// (`?m=blit`). The frames drawn are counted in the canvas's data-frames, as fps.mjs reads.
const canvas = document.getElementById("qp-canvas");
canvas.width = innerWidth;
canvas.height = innerHeight;
const gl = canvas.getContext("webgl2", { antialias: false });
const blit = new URLSearchParams(location.search).get("m") === "blit";
const offscreen = gl.createFramebuffer();
const colour = gl.createRenderbuffer();
gl.bindRenderbuffer(gl.RENDERBUFFER, colour);
gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, canvas.width, canvas.height);
gl.bindFramebuffer(gl.FRAMEBUFFER, offscreen);
gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, colour);
let frames = 0;
function frame() {
  gl.bindFramebuffer(gl.FRAMEBUFFER, blit ? offscreen : null);
  gl.clearColor(0.1, 0.1, 0.12, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  if (blit) {
    const [w, h] = [canvas.width, canvas.height];
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, offscreen);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, h, w, 0, 0, 0, w, h, gl.COLOR_BUFFER_BIT, gl.NEAREST);
  }
  canvas.dataset.frames = String(++frames);
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
