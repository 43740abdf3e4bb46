/** The real wasm core for unit tests in Node (nothing mocked). */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as wasm from '../wasm/sim_core.js';
import { coreFrom, type Core } from './core';

let core: Core | null = null;

export function testCore(): Core {
  if (!core) {
    wasm.initSync({ module: readFileSync(fileURLToPath(new URL('../wasm/sim_core_bg.wasm', import.meta.url))) });
    core = coreFrom(wasm);
  }
  return core;
}

export function graphFile(name: string): string {
  return readFileSync(fileURLToPath(new URL(`../../../graphs/${name}.json`, import.meta.url)), 'utf8');
}
