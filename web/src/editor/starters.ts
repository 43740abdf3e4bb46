/** The New menu's documents: graphs/templates/*.json, bundled as text like the gallery. */
const files = import.meta.glob('../../../graphs/templates/*.json', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

export interface Starter {
  /** File name without .json: also the name the simulation and the autosave know it by. */
  name: string;
  title: string;
  text: string;
  json: string;
}

/** Blank first, then the templates by title. */
export const STARTERS: Starter[] = Object.entries(files)
  .map(([path, json]) => {
    const name = path.replace(/^.*\//, '').replace(/\.json$/, '');
    const v = JSON.parse(json) as { name?: string; description?: string };
    return { name, title: v.name ?? name, text: v.description ?? '', json };
  })
  .sort((a, b) => (a.name === 'blank' ? -1 : b.name === 'blank' ? 1 : a.title.localeCompare(b.title)));
