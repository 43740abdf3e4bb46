/**
 * The example graphs in /graphs, bundled as text so they work in dev and in the
 * production build alike. A missing file is a message in the page, not a build error.
 */
const files = import.meta.glob(['../../graphs/*.json', '!../../graphs/*.archive.json'], {
  query: '?raw',
  import: 'default',
  eager: true,
}) as Record<string, string>;
/** Sampler archives that travel with a graph: `graphs/<graph>.archive.json` (docs/sampler.md). */
const archives = import.meta.glob('../../graphs/*.archive.json', { query: '?raw', import: 'default', eager: true }) as Record<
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

/** The archive shipped with graph `name`, as text, or null. */
export function findArchive(name: string): string | null {
  const hit = Object.entries(archives).find(([path]) => path.replace(/^.*\//, '') === `${name}.archive.json`);
  return hit ? hit[1] : null;
}
