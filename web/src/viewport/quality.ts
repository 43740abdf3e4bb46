/**
 * How much the 3D view spends per frame. On a software WebGL renderer (SwiftShader,
 * llvmpipe: no GPU, e.g. headless Chromium or a VM) multisampling and a 2048² soft shadow
 * map cost most of a frame, so there the view draws without MSAA and with a smaller, harder
 * shadow. `?render=full` or `?render=light` in the page URL forces one (for comparing).
 */
export interface RenderQuality {
  name: 'full' | 'light';
  antialias: boolean;
  shadowMapSize: number;
  shadowRadius: number;
  /** Rendered pixels per CSS pixel, at most (the canvas is scaled up to fill its box). */
  maxPixelRatio: number;
  shadows: boolean;
}

export const FULL: RenderQuality = { name: 'full', antialias: true, shadowMapSize: 2048, shadowRadius: 3, maxPixelRatio: 2, shadows: true };
export const LIGHT: RenderQuality = { name: 'light', antialias: false, shadowMapSize: 1024, shadowRadius: 1, maxPixelRatio: 1, shadows: true };

const SOFTWARE = /swiftshader|llvmpipe|softpipe|software|basic render/i;

/** Pure: the quality for a renderer string and an optional `render` URL parameter. */
export function chooseQuality(renderer: string | null, forced: string | null): RenderQuality {
  if (forced === 'full') return FULL;
  if (forced === 'light') return LIGHT;
  return renderer !== null && SOFTWARE.test(renderer) ? LIGHT : FULL;
}

/** The attributes three.js's WebGLRenderer asks for (r187), without antialiasing: a context
 *  made with them can be handed to it. */
const VIEW_CONTEXT: WebGLContextAttributes = {
  alpha: true,
  depth: true,
  stencil: false,
  antialias: false,
  premultipliedAlpha: true,
  preserveDrawingBuffer: false,
  powerPreference: 'high-performance',
  failIfMajorPerformanceCaveat: false,
};

/** The WebGL renderer's name (null when it cannot be read). */
function nameOf(gl: WebGL2RenderingContext): string | null {
  try {
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER));
  } catch {
    return null;
  }
}

export interface ViewContext {
  quality: RenderQuality;
  /** A context for the view without antialiasing, when the quality wants none; else null
   *  (the renderer makes its own, antialiased one). */
  canvas: HTMLCanvasElement | null;
  context: WebGL2RenderingContext | null;
}

/**
 * The page's quality and, for the light one, the context that told it: on a software
 * renderer making a WebGL context costs seconds, so the one made to read the renderer's
 * name becomes the view's instead of being thrown away.
 */
export function viewContext(): ViewContext {
  const forced = new URLSearchParams(window.location.search).get('render');
  if (forced === 'full') return { quality: FULL, canvas: null, context: null };
  const canvas = document.createElement('canvas');
  let context: WebGL2RenderingContext | null = null;
  try {
    context = canvas.getContext('webgl2', VIEW_CONTEXT);
  } catch {
    context = null;
  }
  const quality = chooseQuality(context ? nameOf(context) : null, forced);
  if (context && !quality.antialias) return { quality, canvas, context };
  context?.getExtension('WEBGL_lose_context')?.loseContext();
  return { quality, canvas: null, context: null };
}
