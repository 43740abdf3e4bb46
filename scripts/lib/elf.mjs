// Is an executable static? Read from its ELF program headers, so that no `file` or `ldd`
// is needed: a dynamically linked executable names its loader (the libc's ld.so) in a
// PT_INTERP header; a static one (also a static PIE) has none, so the kernel runs it as is.
// Layout from the System V ABI's ELF-64 object file format (e_phoff at byte 32, e_phentsize
// at 54, e_phnum at 56; each program header starts with its 4-byte p_type, PT_INTERP = 3,
// and holds p_offset at 8 and p_filesz at 32).
import fs from 'node:fs';
import { fail } from './util.mjs';

const PT_INTERP = 3;

/** The loader a 64-bit little-endian ELF executable asks for (e.g. "/lib64/ld-linux-x86-64.so.2"), or null when static. */
export function elfInterpreter(file) {
  const b = fs.readFileSync(file);
  if (b.length < 64 || b.readUInt32BE(0) !== 0x7f454c46) fail(`${file} is not an ELF file`);
  if (b[4] !== 2 || b[5] !== 1) fail(`${file} is not a 64-bit little-endian ELF file`);
  const phoff = Number(b.readBigUInt64LE(32));
  const phentsize = b.readUInt16LE(54);
  const phnum = b.readUInt16LE(56);
  if (phoff + phentsize * phnum > b.length) fail(`${file}: its program headers lie past the end of the file`);
  for (let i = 0; i < phnum; i++) {
    const h = phoff + i * phentsize;
    if (b.readUInt32LE(h) !== PT_INTERP) continue;
    const off = Number(b.readBigUInt64LE(h + 8));
    const size = Number(b.readBigUInt64LE(h + 32));
    return b.subarray(off, off + size).toString('latin1').replace(/\0+$/, '');
  }
  return null;
}
