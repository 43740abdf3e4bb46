/** Socket colours per port type, the same on handles, wires, the palette and the inspector
 *  (Blender: grey for numbers, pink for booleans, violet for vectors). */
import type { PortType } from '../document/types';

export const PORT_COLORS: Record<PortType, string> = {
  scalar: '#a1a8b3',
  bool: '#e86fb4',
  vec3: '#7b6cf0',
  any: '#e0c050',
};

export const PORT_LABEL: Record<PortType, string> = {
  scalar: 'scalar',
  bool: 'bool / step',
  vec3: 'vec3',
  any: 'any',
};
