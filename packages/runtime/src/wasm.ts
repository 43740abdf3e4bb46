// The sim-core WebAssembly module, started once per JS realm (page, worker, Node process).
// The wasm travels inside the package, gzipped and base64-encoded in a JS module, so nothing
// is fetched at run time; DecompressionStream (Node >= 18, every current browser) unpacks it.
import init from './core/sim_core.js';

let ready: Promise<void> | undefined;

function base64Bytes(text: string): Uint8Array {
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

async function gunzip(bytes: Uint8Array): Promise<ArrayBuffer> {
  const stream = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(stream).arrayBuffer();
}

async function start(): Promise<void> {
  // A separate chunk: a bundler loads the 1.5 MB of text only when a simulation is made.
  const { WASM_GZIP_BASE64 } = await import('./core/wasm-inline.js');
  await init({ module_or_path: await gunzip(base64Bytes(WASM_GZIP_BASE64)) });
}

/** Resolves once the core is instantiated; a failed start is retried on the next call. */
export function ensureCore(): Promise<void> {
  if (!ready) {
    ready = start();
    ready.catch(() => {
      ready = undefined;
    });
  }
  return ready;
}
