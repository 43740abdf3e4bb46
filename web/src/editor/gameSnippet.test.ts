import { describe, expect, it } from 'vitest';
import fs from 'node:fs';
import { INSTALL_LINE, gameSnippet, snippetStem } from './gameSnippet';

const walk = fs.readFileSync(new URL('../../../graphs/walk.json', import.meta.url), 'utf8');

/** The object literal after `export const graph = `, up to the line that ends it. */
function embedded(snippet: string): unknown {
  const start = snippet.indexOf('export const graph = ') + 'export const graph = '.length;
  const end = snippet.indexOf(';\n\n/**', start);
  return JSON.parse(snippet.slice(start, end));
}

describe('gameSnippet', () => {
  it('embeds the document exactly and says how to install', () => {
    const s = gameSnippet(walk);
    expect(embedded(s)).toEqual(JSON.parse(walk));
    expect(s).toContain(INSTALL_LINE);
    expect(s).toContain("from '@motion-networks/runtime/three'");
    expect(s.startsWith('// Walk: a Motion Networks controller')).toBe(true);
  });

  it('keeps a hostile name inside its comment', () => {
    const doc = JSON.stringify({ format: 'mnet-graph/2', name: 'x */ alert(1) /*\nmore' });
    const s = gameSnippet(doc);
    expect(s.split('\n')[0]).toBe('// x * / alert(1) /* more: a Motion Networks controller, live in a three.js scene.');
    expect(snippetStem(doc)).toBe('x_alert_1_more');
    expect(embedded(s)).toEqual(JSON.parse(doc));
  });
});
