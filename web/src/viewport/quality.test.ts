import { describe, expect, it } from 'vitest';
import { FULL, LIGHT, chooseQuality } from './quality';

describe('chooseQuality', () => {
  it('draws light on software renderers', () => {
    expect(chooseQuality('ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)', null)).toBe(LIGHT);
    expect(chooseQuality('llvmpipe (LLVM 15.0.6, 256 bits)', null)).toBe(LIGHT);
  });
  it('draws full on a GPU or when the renderer is unknown', () => {
    expect(chooseQuality('ANGLE (NVIDIA, NVIDIA GeForce RTX 3080 Direct3D11 vs_5_0 ps_5_0, D3D11)', null)).toBe(FULL);
    expect(chooseQuality(null, null)).toBe(FULL);
  });
  it('follows ?render= when given', () => {
    expect(chooseQuality('SwiftShader', 'full')).toBe(FULL);
    expect(chooseQuality('NVIDIA', 'light')).toBe(LIGHT);
  });
});
