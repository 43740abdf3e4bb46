import { describe, expect, it } from 'vitest';
import { shortcutFor } from '../ui/keyboard';
import { editorActionFor } from './editorKeys';

describe('editor shortcuts', () => {
  it('maps the node-editor conventions', () => {
    expect(editorActionFor({ key: 'z', ctrlKey: true })).toBe('undo');
    expect(editorActionFor({ key: 'Z', ctrlKey: true, shiftKey: true })).toBe('redo');
    expect(editorActionFor({ key: 'c', metaKey: true })).toBe('copy');
    expect(editorActionFor({ key: 'v', ctrlKey: true })).toBe('paste');
    expect(editorActionFor({ key: 'd', ctrlKey: true })).toBe('duplicate');
    expect(editorActionFor({ key: 'A', shiftKey: true })).toBe('palette');
    expect(editorActionFor({ key: 'L', shiftKey: true })).toBe('arrange');
    expect(editorActionFor({ key: 'f', ctrlKey: true })).toBe('find');
    expect(editorActionFor({ key: 'f' })).toBe('fit');
    expect(editorActionFor({ key: 'Delete' })).toBe('delete');
    expect(editorActionFor({ key: 'g', ctrlKey: true })).toBe('group');
  });

  it('frames, detaches and collapses the Blender way', () => {
    expect(editorActionFor({ key: 'j', ctrlKey: true })).toBe('frame');
    expect(editorActionFor({ key: 'p', altKey: true })).toBe('unframe');
    // a Mac's Option+P types π: the physical key still counts
    expect(editorActionFor({ key: 'π', altKey: true, code: 'KeyP' })).toBe('unframe');
    expect(editorActionFor({ key: 'h' })).toBe('collapse');
    expect(editorActionFor({ key: 'H', shiftKey: true })).toBeNull();
    expect(editorActionFor({ key: 'z', altKey: true })).toBeNull();
    expect(editorActionFor({ key: 'h', target: { tagName: 'TEXTAREA' } })).toBeNull();
  });

  it('Backspace deletes in the editor but still resets elsewhere', () => {
    expect(editorActionFor({ key: 'Backspace' })).toBe('delete');
    expect(shortcutFor({ key: 'Backspace' })).toBe('reset');
  });

  it('stays out of text fields', () => {
    const input = { tagName: 'INPUT', type: 'number' };
    expect(editorActionFor({ key: 'Backspace', target: input })).toBeNull();
    expect(editorActionFor({ key: 'z', ctrlKey: true, target: input })).toBeNull();
    expect(editorActionFor({ key: 'a' })).toBeNull();
  });
});
