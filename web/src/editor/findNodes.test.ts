import { describe, expect, it } from 'vitest';
import { graphFile, testCore } from '../document/testCore';
import { parseDoc } from '../document/store';
import { findNodes } from './findNodes';

describe('findNodes', () => {
  const catalog = testCore().catalog;
  const walk = parseDoc(graphFile('walk'));

  it('finds a node by its id, whole matches first', () => {
    expect(findNodes(catalog, walk, 'stance_state')[0]).toMatchObject({ id: 'stance_state', field: 'id' });
  });
  it('finds the output that drives a channel', () => {
    const hit = findNodes(catalog, walk, 'effector/left_foot/position')[0];
    expect(hit).toMatchObject({ id: 'left_foot_out', field: 'channel' });
  });
  it('finds by type and by label, case-insensitively', () => {
    expect(findNodes(catalog, walk, 'MODULATION', 100).every((h) => h.type === 'modulation')).toBe(true);
    expect(findNodes(catalog, walk, 'modulation', 100).length).toBeGreaterThan(3);
    const stand = parseDoc(graphFile('stand'));
    expect(findNodes(catalog, stand, 'knee bend')[0]).toMatchObject({ id: 'knee_bend', field: 'label' });
  });
  it('finds nothing for an empty query or a miss', () => {
    expect(findNodes(catalog, walk, '  ')).toEqual([]);
    expect(findNodes(catalog, walk, 'no such node anywhere')).toEqual([]);
  });
});
