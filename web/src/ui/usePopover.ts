/** A popover's open state that closes when the pointer goes down outside its box. */
import { useEffect, useRef, useState, type RefObject } from 'react';

export function usePopover(): { open: boolean; setOpen: (open: boolean) => void; box: RefObject<HTMLDivElement | null> } {
  const [open, setOpen] = useState(false);
  const box = useRef<HTMLDivElement>(null);
  useEffect(() => {
    if (!open) return;
    const away = (e: PointerEvent) => !box.current?.contains(e.target as Node) && setOpen(false);
    window.addEventListener('pointerdown', away, true);
    return () => window.removeEventListener('pointerdown', away, true);
  }, [open]);
  return { open, setOpen, box };
}
