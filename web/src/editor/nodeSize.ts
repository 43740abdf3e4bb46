/**
 * How big a node box is before the browser has drawn it: an estimate from what NodeView
 * renders (the title row, one 20 px row per socket, the channel list) and the sizes in
 * editor.css. It errs on the large side: Arrange must never overlap boxes it guessed, and
 * output sockets get room for the live value that shows while the graph runs.
 */
import type { NodeData } from './NodeView';

export interface Box {
  width: number;
  height: number;
}

type SizedData = Pick<NodeData, 'title' | 'type' | 'ports' | 'channels'>;

const MIN_WIDTH = 168; // .gnode min-width
const BORDER = 2;
const HEAD = 27; // .gnode-head: 4 px padding twice and a 12 px line (or the 18 px badge)
const BODY_PAD_TOP = 3;
const BODY_PAD = 8;
const ROW = 20; // .socket-row
const CHANNEL_LINE = 13; // 10 px monospace
const CHANNELS_PAD = 5;
const NOTE = 18; // "unknown type"
const LIVE = 138; // .live: up to 130 px and its padding
const SANS = 7; // px per character, 12 px sans-serif (upper bound for ids and labels)
const MONO = 6.1; // px per character, 10 px monospace

/** The box NodeView draws for `d`, in flow units (zoom 1); `collapsed`: its header only. */
export function estimateNodeSize(d: SizedData, collapsed = false): Box {
  const shown = Math.min(d.channels.length, 4) + (d.channels.length > 4 ? 1 : 0);
  // 24 px beyond the text: the collapse toggle (16 px and a 6 px gap)
  const title = Math.min(190, d.title.length * SANS) + (d.title !== d.type ? 6 + d.type.length * MONO : 0) + 24;
  const head = 16 + title;
  const ins = Math.max(0, ...d.ports.inputs.map((p) => 24 + 10 + p.name.length * SANS));
  const outs = Math.max(0, ...d.ports.outputs.map((p) => 24 + LIVE + 6 + p.name.length * SANS));
  const chans = Math.max(0, ...d.channels.slice(0, 4).map((c) => 20 + c.length * MONO));
  const width = Math.ceil(Math.max(MIN_WIDTH, head, ins, outs, chans) + BORDER);
  if (collapsed) return { width: Math.ceil(Math.max(MIN_WIDTH, head) + BORDER), height: BORDER + HEAD };
  const rows = d.ports.inputs.length + d.ports.outputs.length;
  const height = Math.ceil(
    BORDER + HEAD + BODY_PAD + rows * ROW + (shown ? CHANNELS_PAD + shown * CHANNEL_LINE : 0) + (d.ports.known ? 0 : NOTE),
  );
  return { width, height };
}

/** Where a socket sits on the box (y from the top): outputs come first, then inputs. */
export function socketY(d: Pick<NodeData, 'ports'>, side: 'in' | 'out', index: number): number {
  const row = side === 'out' ? index : d.ports.outputs.length + index;
  return BORDER / 2 + HEAD + BODY_PAD_TOP + row * ROW + ROW / 2;
}
