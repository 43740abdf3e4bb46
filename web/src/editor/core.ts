/**
 * The core on the UI thread, for the questions the editor asks it: the node catalog, "is
 * this graph valid?" and "would this wire be accepted?". The same wasm module the worker
 * runs; no semantics here.
 */
import init, { catalog_json, check_edge_json, validate_json } from '../wasm/sim_core.js';
import { parseCatalog, type Catalog } from './catalog';

export interface Problem {
  message: string;
  place?: string;
  node?: string;
  port?: string;
}

export interface Report {
  ok: boolean;
  errors: Problem[];
  warnings: Problem[];
}

export type Verdict = { ok: true } | { ok: false; reason: string };

export interface Core {
  catalog: Catalog;
  validate(json: string): Report;
  /** The core's verdict on a wire `from` -> `to` ("node.port") added to the graph `json`. */
  checkEdge(json: string, from: string, to: string): Verdict;
}

function asProblems(v: unknown): Problem[] {
  if (!Array.isArray(v)) return [];
  return v.map((p) => (typeof p === 'string' ? { message: p } : (p as Problem)));
}

/** Wraps the wasm exports (already initialised) as a Core. */
export function coreFrom(
  catalogJson: () => string,
  validateJson: (s: string) => string,
  checkEdgeJson: (graph: string, from: string, to: string) => string,
): Core {
  const catalog = parseCatalog(catalogJson());
  return {
    catalog,
    checkEdge(json, from, to) {
      try {
        const v = JSON.parse(checkEdgeJson(json, from, to)) as { ok?: boolean; reason?: string };
        return v.ok === true ? { ok: true } : { ok: false, reason: v.reason ?? 'refused by the core' };
      } catch (err) {
        return { ok: false, reason: `the core could not check the wire: ${String(err)}` };
      }
    },
    validate(json) {
      try {
        const r = JSON.parse(validateJson(json)) as { ok?: boolean; errors?: unknown; warnings?: unknown };
        return { ok: r.ok === true, errors: asProblems(r.errors), warnings: asProblems(r.warnings) };
      } catch (err) {
        return { ok: false, errors: [{ message: `the core could not validate the graph: ${String(err)}` }], warnings: [] };
      }
    },
  };
}

let loading: Promise<Core> | null = null;

export function loadCore(): Promise<Core> {
  loading ??= init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) }).then(() =>
    coreFrom(catalog_json, validate_json, check_edge_json),
  );
  return loading;
}

/** Problems grouped by the node they name (template instances: by the instance, the part
 *  before the first "/"), and those that name no node. */
export function problemsByNode(report: Report | null): { byNode: Map<string, Problem[]>; general: Problem[] } {
  const byNode = new Map<string, Problem[]>();
  const general: Problem[] = [];
  for (const p of report?.errors ?? []) {
    if (!p.node) {
      general.push(p);
      continue;
    }
    const id = p.node.split('/')[0];
    byNode.set(id, [...(byNode.get(id) ?? []), p]);
  }
  return { byNode, general };
}
