import { describe, expect, it } from 'vitest';
import { checkConnection, typesCompatible } from './rules';
import { parseDoc } from '../document/store';
import { graphFile, testCore } from '../document/testCore';
import type { GraphDoc } from '../document/types';

const core = testCore();
const { catalog, validate } = core;

function doc(extra: GraphDoc['nodes'], edges: GraphDoc['edges'] = []): GraphDoc {
  const d = parseDoc(graphFile('stand'));
  return { ...d, nodes: [...d.nodes, ...extra], edges: [...d.edges, ...edges] };
}
const at = (node: string, port: string) => ({ node, port });

describe('connection rules', () => {
  it('types, as the catalog lists them: same type, bool into scalar, any takes all', () => {
    expect(typesCompatible(catalog, 'scalar', 'scalar')).toBe(true);
    expect(typesCompatible(catalog, 'bool', 'scalar')).toBe(true);
    expect(typesCompatible(catalog, 'scalar', 'bool')).toBe(false);
    expect(typesCompatible(catalog, 'vec3', 'scalar')).toBe(false);
    expect(typesCompatible(catalog, 'vec3', 'any')).toBe(true);
  });

  it('refuses a scalar into a bool input with the reason, as the core would', () => {
    const d = doc([{ id: 'inv', type: 'invert' }]);
    const v = checkConnection(core, d, at('knee_bend', 'out'), at('inv', 'in'));
    expect(v).toEqual({ ok: false, reason: expect.stringContaining('type mismatch: scalar') });
    const withEdge = { ...d, edges: [...d.edges, { from: 'knee_bend.out', to: 'inv.in' }] };
    expect(validate(JSON.stringify(withEdge)).errors.some((e) => e.node === 'inv' && /type mismatch/.test(e.message))).toBe(true);
  });

  it('accepts a bool into a scalar input and anything into an output node', () => {
    const d = doc([{ id: 'g', type: 'gain' }]);
    expect(checkConnection(core, d, at('both_feet', 'out'), at('g', 'in')).ok).toBe(true);
    expect(checkConnection(core, d, at('g', 'out'), at('knees', 'in')).ok).toBe(true);
  });

  it('refuses a cycle, and so does the core', () => {
    const d = doc([{ id: 'a', type: 'gain' }, { id: 'b', type: 'gain' }], [{ from: 'a.out', to: 'b.in' }]);
    const v = checkConnection(core, d, at('b', 'out'), at('a', 'in'));
    expect(v.ok).toBe(false);
    expect(!v.ok && v.reason).toMatch(/cycle/);
    expect(checkConnection(core, d, at('a', 'out'), at('a', 'in')).ok).toBe(false);
    const looped = { ...d, edges: [...d.edges, { from: 'b.out', to: 'a.in' }] };
    expect(validate(JSON.stringify(looped)).errors.some((e) => /cycle/.test(e.message))).toBe(true);
  });

  it('refuses ports that do not exist', () => {
    expect(checkConnection(core, doc([]), at('knees', 'in'), at('hips', 'in')).ok).toBe(false);
  });
});
