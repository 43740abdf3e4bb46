/** One graph node as the catalog describes it: title, typed sockets, live values, badges. */
import { Handle, Position, type Node, type NodeProps } from '@xyflow/react';
import { memo } from 'react';
import type { CatalogPort, NodePorts } from '../document/catalog';
import { useEditor } from '../document/context';
import { CollapseToggle } from './CollapseToggle';
import type { Problem } from '../document/core';
import { useLiveValue } from './hooks';
import { PORT_COLORS, PORT_LABEL } from './ports';

export interface NodeData extends Record<string, unknown> {
  /** Drawn as its header only, every wire ending there (editor data `collapsed`). */
  collapsed: boolean;
  title: string;
  type: string;
  category: string;
  ports: NodePorts;
  problems: Problem[];
  /** Values of `channels` params, shown on the node (what an output drives). */
  channels: string[];
}

export type GraphFlowNode = Node<NodeData, 'mnet'>;

function LiveValue({ node, port }: { node: string; port: string }) {
  const { client } = useEditor();
  const text = useLiveValue(client, `${node}.${port}`);
  return text ? <span className="live" data-live={text}>{text}</span> : null;
}

function Socket({ node, port, side, bad }: { node: string; port: CatalogPort; side: 'in' | 'out'; bad: boolean }) {
  const tip = `${port.name}: ${PORT_LABEL[port.type]}${port.multiple ? ', many wires' : ''}${port.required === false ? ', optional' : ''}${port.doc ? ` — ${port.doc}` : ''}`;
  return (
    <div className={`socket-row ${side}`} title={tip}>
      <Handle
        type={side === 'in' ? 'target' : 'source'}
        position={side === 'in' ? Position.Left : Position.Right}
        id={port.name}
        className={`port port-${port.type}${bad ? ' port-bad' : ''}${port.multiple ? ' port-multi' : ''}`}
        style={{ background: PORT_COLORS[port.type] }}
        data-port={`${node}.${port.name}`}
        data-port-type={port.type}
      />
      {side === 'out' && <LiveValue node={node} port={port.name} />}
      <span className="socket-name">{port.name}</span>
    </div>
  );
}

/** A collapsed node's sockets: all at the middle of its header, unlabelled. */
function HeaderSockets({ node, ports }: { node: string; ports: NodePorts }) {
  const handle = (p: CatalogPort, side: 'in' | 'out') => (
    <Handle
      key={`${side}-${p.name}`}
      type={side === 'in' ? 'target' : 'source'}
      position={side === 'in' ? Position.Left : Position.Right}
      id={p.name}
      className={`port port-${p.type} port-collapsed`}
      style={{ background: PORT_COLORS[p.type] }}
      data-port={`${node}.${p.name}`}
      data-port-type={p.type}
      title={`${p.name}: ${PORT_LABEL[p.type]}`}
    />
  );
  return (
    <>
      {ports.inputs.map((p) => handle(p, 'in'))}
      {ports.outputs.map((p) => handle(p, 'out'))}
    </>
  );
}

export const NodeView = memo(function NodeView({ id, data, selected }: NodeProps<GraphFlowNode>) {
  const { store } = useEditor();
  const { title, type, category, ports, problems, channels, collapsed } = data;
  const badPorts = new Set(problems.map((p) => p.port).filter(Boolean));
  const toggle = () => store.toggleCollapsed([id]);
  return (
    <div
      className={`gnode cat-${category}${selected ? ' selected' : ''}${problems.length ? ' has-errors' : ''}${ports.known ? '' : ' unknown'}${collapsed ? ' collapsed' : ''}`}
      data-node={id}
      data-collapsed={collapsed || undefined}
    >
      {/* Blender's collapse arrow; double-clicking the header does the same */}
      <div className="gnode-head" onDoubleClick={toggle}>
        <CollapseToggle collapsed={collapsed} what="node" onToggle={toggle} />
        <span className="gnode-title">{title}</span>
        {title !== type && <span className="gnode-type">{type}</span>}
        {problems.length > 0 && (
          <span className="badge" role="status" aria-label={`${problems.length} error${problems.length > 1 ? 's' : ''}`}
            title={problems.map((p) => p.message).join('\n')}>
            {problems.length}
          </span>
        )}
      </div>
      {collapsed ? (
        <HeaderSockets node={id} ports={ports} />
      ) : (
        <div className="gnode-body">
          {ports.outputs.map((p) => (
            <Socket key={`o-${p.name}`} node={id} port={p} side="out" bad={badPorts.has(p.name)} />
          ))}
          {ports.inputs.map((p) => (
            <Socket key={`i-${p.name}`} node={id} port={p} side="in" bad={badPorts.has(p.name)} />
          ))}
          {channels.length > 0 && (
            <ul className="gnode-channels">
              {channels.slice(0, 4).map((c, i) => (
                <li key={i}>{c}</li>
              ))}
              {channels.length > 4 && <li>+{channels.length - 4} more</li>}
            </ul>
          )}
          {!ports.known && <div className="gnode-note">unknown type</div>}
          {/* the first error in words on the selected node; all of them on the badge's tooltip */}
          {selected && problems.length > 0 && <div className="gnode-error">{problems[0].message}</div>}
        </div>
      )}
    </div>
  );
});
