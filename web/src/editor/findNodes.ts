/** Find (Ctrl+F): the nodes whose id, label, type or a channel they drive contain the query. */
import type { Catalog } from '../document/catalog';
import type { GraphDoc } from '../document/types';
import { nodeData } from './flowModel';

export interface FindHit {
  id: string;
  title: string;
  type: string;
  /** What matched, shown beside the title. */
  field: 'id' | 'label' | 'type' | 'channel';
  text: string;
}

/** Best first: a whole match before a match at the start before one inside; then file order. */
export function findNodes(catalog: Catalog, doc: GraphDoc, query: string, limit = 8): FindHit[] {
  const q = query.trim().toLowerCase();
  if (!q) return [];
  const hits: (FindHit & { rank: number; at: number })[] = [];
  doc.nodes.forEach((n, at) => {
    const data = nodeData(catalog, doc, n);
    const fields: [FindHit['field'], string][] = [
      ['id', n.id],
      ['label', n.label ?? ''],
      ['type', n.type],
      ...data.channels.map((c): [FindHit['field'], string] => ['channel', c]),
    ];
    let best: { rank: number; field: FindHit['field']; text: string } | null = null;
    for (const [field, text] of fields) {
      const t = text.toLowerCase();
      const i = t.indexOf(q);
      if (i < 0) continue;
      const rank = t === q ? 0 : i === 0 ? 1 : 2;
      if (!best || rank < best.rank) best = { rank, field, text };
    }
    if (best) hits.push({ id: n.id, title: data.title, type: n.type, field: best.field, text: best.text, rank: best.rank, at });
  });
  return hits
    .sort((a, b) => a.rank - b.rank || a.at - b.at)
    .slice(0, limit)
    .map(({ rank: _r, at: _a, ...h }) => h);
}
