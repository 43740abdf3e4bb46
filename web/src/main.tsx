/**
 * The page's entry, kept small: it asks for the app's bundle (startApp.tsx: React, three.js,
 * the editor), and while that downloads it starts the two slowest steps to the first frame,
 * the simulation worker and the 3D view's WebGL context (startup/early.ts).
 */
import './styles.css';
import { startEarly } from './startup/early';

const app = import('./startApp');
startEarly();
app.catch((err: unknown) => {
  document.getElementById('root')!.textContent = `Motion Networks could not load: ${err instanceof Error ? err.message : String(err)}`;
});
