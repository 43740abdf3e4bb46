import { describe, expect, it } from 'vitest';
import { nodeTitle } from './flowModel';

describe('nodeTitle', () => {
  it('shows the label first', () => {
    expect(nodeTitle({ id: 'forward_velocity', type: 'constant', label: 'Desired speed' })).toBe('Desired speed');
  });
  it('shows a name a person gave as the id', () => {
    expect(nodeTitle({ id: 'forward_velocity', type: 'constant' })).toBe('forward_velocity');
  });
  it("shows the type for the editor's own ids", () => {
    expect(nodeTitle({ id: 'spline', type: 'spline' })).toBe('spline');
    expect(nodeTitle({ id: 'spline_12', type: 'spline' })).toBe('spline');
    expect(nodeTitle({ id: 'spline_x', type: 'spline' })).toBe('spline_x');
  });
  it('names a template instance by its template', () => {
    expect(nodeTitle({ id: 'leg_2', type: 'template', params: { template: 'leg' } })).toBe('leg');
  });
});
