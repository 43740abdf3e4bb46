/** Small inline SVG icons (no icon font, no network). */
const common = { width: 16, height: 16, viewBox: '0 0 16 16', 'aria-hidden': true, focusable: false } as const;

export const PlayIcon = () => (
  <svg {...common}>
    <path d="M4 2.5v11l9-5.5z" fill="currentColor" />
  </svg>
);
export const PauseIcon = () => (
  <svg {...common}>
    <rect x="3.5" y="2.5" width="3" height="11" rx="0.6" fill="currentColor" />
    <rect x="9.5" y="2.5" width="3" height="11" rx="0.6" fill="currentColor" />
  </svg>
);
export const StepIcon = () => (
  <svg {...common}>
    <path d="M3 2.5v11l7-5.5z" fill="currentColor" />
    <rect x="11" y="2.5" width="2.2" height="11" rx="0.5" fill="currentColor" />
  </svg>
);
export const ResetIcon = () => (
  <svg {...common}>
    <rect x="2.8" y="2.5" width="2.2" height="11" rx="0.5" fill="currentColor" />
    <path d="M13 2.5v11l-7-5.5z" fill="currentColor" />
  </svg>
);
export const LogoIcon = () => (
  <svg width="20" height="20" viewBox="0 0 20 20" aria-hidden focusable={false}>
    <circle cx="4" cy="10" r="2.4" fill="#3f8cff" />
    <circle cx="16" cy="4.5" r="2.4" fill="#ffc940" />
    <circle cx="16" cy="15.5" r="2.4" fill="#ff7043" />
    <path d="M6 9.2 13.8 5.3M6 10.8l7.8 3.9" stroke="#c3c8d2" strokeWidth="1.4" fill="none" />
  </svg>
);
