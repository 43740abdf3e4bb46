/** The core's errors about one part of the document, each with the place it names (e.g.
 *  `world.boxes[3].size[1]`), announced as an alert; nothing when there are none. */
export function PlaceErrors({ issues, label }: { issues: readonly { place: string; message: string }[]; label: string }) {
  if (!issues.length) return null;
  return (
    <div role="alert">
      <ul className="inspector-problems" aria-label={label}>
        {issues.map((p, i) => (
          <li key={i}>
            <code>{p.place}</code> {p.message}
          </li>
        ))}
      </ul>
    </div>
  );
}
