/** True while the window is narrower than the phone layout's threshold (a media query, so
 *  rotating a phone or resizing a window switches the layout). */
import { useEffect, useState } from 'react';

export const PHONE_MAX_WIDTH = 760;
const QUERY = `(max-width: ${PHONE_MAX_WIDTH}px)`;

export function useNarrow(): boolean {
  const [narrow, setNarrow] = useState(() => typeof matchMedia !== 'undefined' && matchMedia(QUERY).matches);
  useEffect(() => {
    const m = matchMedia(QUERY);
    const on = () => setNarrow(m.matches);
    m.addEventListener('change', on);
    on();
    return () => m.removeEventListener('change', on);
  }, []);
  return narrow;
}
