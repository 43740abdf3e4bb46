/**
 * The example graphs in /graphs, bundled as text so they work in dev and in the
 * production build alike. A missing file is a message in the page, not a build error.
 */
const files = import.meta.glob('../../graphs/*.json', { query: '?raw', import: 'default', eager: true }) as Record<
  string,
  string
>;

export interface GraphFile {
  name: string;
  json: string;
}

export const GRAPHS: GraphFile[] = Object.entries(files)
  .map(([path, json]) => ({ name: path.replace(/^.*\//, '').replace(/\.json$/, ''), json }))
  .sort((a, b) => (a.name === 'stand' ? -1 : b.name === 'stand' ? 1 : a.name.localeCompare(b.name)));

export const DEFAULT_GRAPH = 'stand';

export function findGraph(name: string): GraphFile | null {
  return GRAPHS.find((g) => g.name === name) ?? null;
}
