/**
 * The sampler archive of the open graph, lifted out of the sampler panel so the share
 * button and a share link's opening see it too. Each archive is kept with the name of the
 * graph it was loaded for: another graph's archive is never shown or shared. It holds
 * text (and the parsed view the charts draw); what an archive means is the core's.
 * Framework-free.
 */
import type { ArchiveView } from './protocol';

export interface LoadedArchive {
  /** The graph (as the sim names it) the archive was loaded for. */
  graph: string;
  text: string;
  view: ArchiveView;
}

type Listener = () => void;

export class ArchiveStore {
  private loaded: LoadedArchive | null = null;
  /** What the sliders interpolate now (this run's archive or the loaded one), as the panel last said. */
  private current: { graph: string; text: string } | null = null;
  private listeners = new Set<Listener>();

  subscribe = (fn: Listener): (() => void) => {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  };
  getLoaded = (): LoadedArchive | null => this.loaded;

  /** Loads an archive opened from a file, shipped or shared; throws when the text is not JSON. */
  load(graph: string, text: string): void {
    this.loaded = { graph, text, view: JSON.parse(text) as ArchiveView };
    this.listeners.forEach((l) => l());
  }

  /** Drops the loaded archive unless it belongs to `graph` (another graph was opened). */
  keepOnly(graph: string | null): void {
    if (!this.loaded || this.loaded.graph === graph) return;
    this.loaded = null;
    this.listeners.forEach((l) => l());
  }

  /** The panel says which archive drives its sliders (null: none). */
  setCurrent(graph: string, text: string | null): void {
    this.current = text === null ? null : { graph, text };
  }

  /** The archive to share with graph `graph`, or null. */
  currentFor(graph: string): string | null {
    return this.current?.graph === graph ? this.current.text : null;
  }
}
