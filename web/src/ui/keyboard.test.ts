import { describe, expect, it } from 'vitest';
import { isTypingTarget, shortcutFor } from './keyboard';

const body = { tagName: 'BODY' };

describe('shortcutFor', () => {
  it('maps Space, Backspace and the step keys', () => {
    expect(shortcutFor({ key: ' ', target: body })).toBe('toggle-play');
    expect(shortcutFor({ key: 'Backspace', target: body })).toBe('reset');
    expect(shortcutFor({ key: 'ArrowRight', target: body })).toBe('step');
    expect(shortcutFor({ key: 'a', target: body })).toBeNull();
  });

  it('does not fire while typing', () => {
    for (const target of [
      { tagName: 'INPUT', type: 'text' },
      { tagName: 'INPUT', type: 'number' },
      { tagName: 'INPUT' },
      { tagName: 'TEXTAREA' },
      { tagName: 'SELECT' },
      { tagName: 'DIV', isContentEditable: true },
    ]) {
      expect(shortcutFor({ key: ' ', target })).toBeNull();
      expect(shortcutFor({ key: 'Backspace', target })).toBeNull();
    }
  });

  it('leaves Space to a focused button but still resets on Backspace', () => {
    expect(shortcutFor({ key: ' ', target: { tagName: 'BUTTON' } })).toBeNull();
    expect(shortcutFor({ key: 'Backspace', target: { tagName: 'BUTTON' } })).toBe('reset');
  });

  it('ignores modified and auto-repeated toggles', () => {
    expect(shortcutFor({ key: 'Backspace', ctrlKey: true, target: body })).toBeNull();
    expect(shortcutFor({ key: ' ', repeat: true, target: body })).toBeNull();
    expect(shortcutFor({ key: 'ArrowRight', repeat: true, target: body })).toBe('step');
  });
});

describe('isTypingTarget', () => {
  it('treats checkboxes and ranges as not typing', () => {
    expect(isTypingTarget({ tagName: 'INPUT', type: 'checkbox' })).toBe(false);
    expect(isTypingTarget({ tagName: 'input', type: 'RANGE' })).toBe(false);
    expect(isTypingTarget(null)).toBe(false);
  });
});
