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

/** The WebGL renderer's name, from a throwaway context (null when it cannot be read). */
export function rendererName(): string | null {
  try {
    const gl = document.createElement('canvas').getContext('webgl2') ?? document.createElement('canvas').getContext('webgl');
    if (!gl) return null;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return name;
  } catch {
    return null;
  }
}

export function pageQuality(): RenderQuality {
  return chooseQuality(rendererName(), new URLSearchParams(window.location.search).get('render'));
}
