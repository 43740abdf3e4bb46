/** The core's character-from functions once the wasm module is loaded (null until then). */
import { useEffect, useState } from 'react';
import * as wasm from '../wasm/sim_core.js';
import { loadCore } from '../document/core';
import { fromFns, type FromFns } from './fromCore';

export function useFromCore(): FromFns | null {
  const [fns, setFns] = useState<FromFns | null>(null);
  useEffect(() => {
    let live = true;
    loadCore().then(
      () => live && setFns(fromFns(wasm)),
      () => {},
    );
    return () => {
      live = false;
    };
  }, []);
  return fns;
}
