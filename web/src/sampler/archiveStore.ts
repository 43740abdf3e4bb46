/**
 * The sampler archive of the open graph, lifted out of the sampler panel so the share
 * button and a share link's opening see it too. Each archive is kept with the name of the
 * graph it was loaded for: another graph's archive is never shown or shared. It holds
 * text (and the parsed view the charts draw); what an archive means is the core's.
 * A zustand vanilla store of the loaded archive.
 */
import { createStore } from 'zustand/vanilla';
import type { ArchiveView } from './protocol';

export interface LoadedArchive {
  /** The graph (as the sim names it) the archive was loaded for. */
  graph: string;
  text: string;
  view: ArchiveView;
}

export class ArchiveStore {
  /** The loaded archive, or null. */
  readonly state = createStore<LoadedArchive | null>()(() => null);
  /** What the sliders interpolate now (this run's archive or the loaded one), as the panel last said. */
  private current: { graph: string; text: string } | null = null;

  getLoaded = (): LoadedArchive | null => this.state.getState();

  /** Loads an archive opened from a file, shipped or shared; throws when the text is not JSON. */
  load(graph: string, text: string): void {
    this.state.setState({ graph, text, view: JSON.parse(text) as ArchiveView }, true);
  }

  /** Drops the loaded archive unless it belongs to `graph` (another graph was opened). */
  keepOnly(graph: string | null): void {
    const loaded = this.getLoaded();
    if (!loaded || loaded.graph === graph) return;
    this.state.setState(null, true);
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
