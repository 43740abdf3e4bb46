/** A frame: a titled, coloured box under its nodes, dragged by its title row; collapsed, the
 *  title row alone, where the wires of its hidden members end. */
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { memo } from 'react';
import { useEditor } from '../document/context';
import { CollapseToggle } from './CollapseToggle';
import type { FrameFlowNode } from './flowModel';

export const FrameView = memo(function FrameView({ data, selected }: NodeProps<FrameFlowNode>) {
  const { store } = useEditor();
  const { frame, color, members, hot } = data;
  const collapsed = !!frame.collapsed;
  const title = frame.label || frame.id;
  const toggle = () => store.updateFrame(frame.id, { collapsed: !collapsed });
  return (
    <div
      className={`gframe${selected ? ' selected' : ''}${collapsed ? ' collapsed' : ''}${hot ? ' hot' : ''}`}
      style={{ ['--frame-color' as string]: color }}
      data-frame={frame.id}
      data-members={members.join(' ')}
      data-collapsed={collapsed || undefined}
    >
      <div className="frame-head" onDoubleClick={toggle} title="Drag to move the frame with its nodes; double-click or H to collapse">
        <CollapseToggle collapsed={collapsed} what="frame" onToggle={toggle} />
        <span className="frame-title">{title}</span>
        {collapsed && <span className="frame-count">{members.length} inside</span>}
      </div>
      {/* the ends of the wires to hidden members (React Flow needs a handle to draw to) */}
      <Handle type="target" position={Position.Left} id="in" isConnectable={false} className="frame-port" />
      <Handle type="source" position={Position.Right} id="out" isConnectable={false} className="frame-port" />
    </div>
  );
});
