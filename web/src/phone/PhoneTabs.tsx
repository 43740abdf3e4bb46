/** The phone layout's tabs: the 3D view, the graph editor and the panels, one tap apart. */
export type PhoneTab = 'view' | 'graph' | 'panels';

const TABS: { id: PhoneTab; label: string; panel: string }[] = [
  { id: 'view', label: 'View', panel: 'pane-view' },
  { id: 'graph', label: 'Graph', panel: 'pane-graph' },
  { id: 'panels', label: 'Panels', panel: 'pane-panels' },
];

export function PhoneTabs({ tab, onTab }: { tab: PhoneTab; onTab: (t: PhoneTab) => void }) {
  const move = (d: number) => {
    const i = (TABS.findIndex((t) => t.id === tab) + d + TABS.length) % TABS.length;
    onTab(TABS[i].id);
    document.getElementById(`tab-${TABS[i].id}`)?.focus();
  };
  return (
    <nav className="phone-tabs" aria-label="Views">
      <div role="tablist" aria-label="Views" onKeyDown={(e) => (e.key === 'ArrowRight' ? move(1) : e.key === 'ArrowLeft' ? move(-1) : undefined)}>
        {TABS.map((t) => (
          <button key={t.id} id={`tab-${t.id}`} type="button" role="tab" aria-selected={tab === t.id} aria-controls={t.panel}
            tabIndex={tab === t.id ? 0 : -1} className={tab === t.id ? 'on' : ''} onClick={() => onTab(t.id)}>
            {t.label}
          </button>
        ))}
      </div>
    </nav>
  );
}
