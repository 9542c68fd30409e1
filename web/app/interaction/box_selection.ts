// Box and click selection of cage vertices by their screen projection (pure, no DOM).

/** Screen rectangle in client pixels; corners in any order. */
export interface ScreenRect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/**
 * Projected cage vertices: client-pixel x, y and whether the vertex is in front of the camera
 * (between the near and far planes), per vertex.
 */
export interface ScreenPoints {
  xy: Float64Array;
  visible: Uint8Array;
}

export function normalizeRect(r: ScreenRect): ScreenRect {
  return { x0: Math.min(r.x0, r.x1), y0: Math.min(r.y0, r.y1), x1: Math.max(r.x0, r.x1), y1: Math.max(r.y0, r.y1) };
}

/**
 * Vertices whose projection lies inside the rectangle (edges included), ascending.
 * @param[in] points  projected vertices; vertices behind the camera are never inside
 */
export function verticesInRect(points: ScreenPoints, rect: ScreenRect): number[] {
  const r = normalizeRect(rect);
  const out: number[] = [];
  for (let v = 0; v < points.visible.length; v++) {
    if (!points.visible[v]) continue;
    const x = points.xy[2 * v], y = points.xy[2 * v + 1];
    if (x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1) out.push(v);
  }
  return out;
}

/**
 * Vertices whose projection is within `radius` pixels of (x, y), nearest first.
 * @param[in] points  projected vertices
 */
export function verticesNear(points: ScreenPoints, x: number, y: number, radius: number): number[] {
  const found: { v: number; d2: number }[] = [];
  for (let v = 0; v < points.visible.length; v++) {
    if (!points.visible[v]) continue;
    const dx = points.xy[2 * v] - x, dy = points.xy[2 * v + 1] - y;
    const d2 = dx * dx + dy * dy;
    if (d2 <= radius * radius) found.push({ v, d2 });
  }
  found.sort((a, b) => a.d2 - b.d2 || a.v - b.v);
  return found.map((f) => f.v);
}

/** The selection with `v` added, or removed if it was in (ascending, as a new array). */
export function toggled(selection: readonly number[], v: number): number[] {
  return selection.includes(v) ? selection.filter((u) => u !== v) : [...selection, v].sort((a, b) => a - b);
}

/** Union of two selections, ascending, without duplicates. */
export function united(selection: readonly number[], added: readonly number[]): number[] {
  return [...new Set([...selection, ...added])].sort((a, b) => a - b);
}
