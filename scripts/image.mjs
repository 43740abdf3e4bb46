#!/usr/bin/env node
// npm run image: the container image for sampling on a cluster (deploy/Containerfile): the
// static mnet (musl), tested against the glibc build bit for bit (scripts/static/), then
// `podman build` from a staged context holding only that binary and graphs/.
//   npm run image                              tags motion-networks/mnet:<version> and :latest
//   MNET_IMAGE=registry.example.com/you/mnet npm run image   the same under another name
// The image's name and size are printed at the end; docs/sampler.md has the push and the Job.
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, SIM_CORE, capture, fail, info, main, runOrFail, step } from './lib/util.mjs';
import { MNET_STATIC, MUSL_TARGET, STATIC_TEST, buildNative, buildStatic, ensurePodman, ensureRustTarget, runStaticTest } from './lib/steps.mjs';

const CONTAINERFILE = path.join(ROOT, 'deploy', 'Containerfile');
/** The build context, made anew each time (under target/: ignored by git). */
const CONTEXT = path.join(SIM_CORE, 'target', 'image-context');

await main(async () => {
  const name = process.env.MNET_IMAGE || 'motion-networks/mnet';
  const version = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8')).version;
  const revision = capture('git', ['describe', '--always', '--dirty']) ?? 'unknown';

  ensureRustTarget(MUSL_TARGET);
  buildStatic();
  buildNative();
  step(`Test: the static mnet computes what the glibc one does (${STATIC_TEST})`);
  const tested = runStaticTest();
  if (tested !== 0) fail(`the static mnet differs from the glibc build (${STATIC_TEST} exited ${tested}): no image built`);

  ensurePodman();
  step(`Stage the build context (${path.relative(ROOT, CONTEXT)})`);
  fs.rmSync(CONTEXT, { recursive: true, force: true });
  fs.mkdirSync(CONTEXT, { recursive: true });
  fs.copyFileSync(MNET_STATIC, path.join(CONTEXT, 'mnet'));
  fs.chmodSync(path.join(CONTEXT, 'mnet'), 0o755);
  fs.cpSync(path.join(ROOT, 'graphs'), path.join(CONTEXT, 'graphs'), { recursive: true });
  info('mnet, graphs/');

  step(`Build the image ${name}:${version} (podman build)`);
  runOrFail('podman build', 'podman', [
    'build',
    '--file', path.relative(ROOT, CONTAINERFILE),
    '--tag', `${name}:${version}`,
    '--tag', `${name}:latest`,
    '--build-arg', `VERSION=${version}`,
    '--build-arg', `REVISION=${revision}`,
    path.relative(ROOT, CONTEXT),
  ]);
  const bytes = Number(capture('podman', ['image', 'inspect', `${name}:${version}`, '--format', '{{.Size}}']));
  info(`built ${name}:${version} (also :latest), ${(bytes / 2 ** 20).toFixed(1)} MiB, revision ${revision}`);
  info(`push it: podman push ${name}:${version} <registry>/<you>/mnet:${version}   (docs/sampler.md)`);
  return 0;
});
