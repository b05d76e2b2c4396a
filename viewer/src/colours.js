// Colours shared with the SVG (src/tensegrone/viz/drawing.cpp labelColour): the paper's Fig. 9 uses
// red for air, blue for the ground and green for an obstacle's top; further tops take a palette.
const TOPS = ['#2ca02c', '#9467bd', '#ff9f1c', '#17becf', '#bcbd22', '#8c564b', '#e377c2', '#7f7f7f'];

const MAP_SURFACE_BASE = 1 << 20;

export function labelId(label) {
  if (label === 'air' || label === -2) return -2;
  if (label === 'ground' || label === -1 || label === undefined || label === null) return -1;
  return Number(label);
}

export function labelColour(label) {
  const id = labelId(label);
  if (id === -2) return '#e4572e';
  if (id === -1) return '#3b75c4';
  return TOPS[id % TOPS.length];
}

export function labelName(label) {
  const id = labelId(label);
  // A map's top K is surface 2^20 + K (docs/plan.md): named as `tensegrone info` lists it.
  return id === -2 ? 'air' : id === -1 ? 'ground' : id >= MAP_SURFACE_BASE ? `map ${id - MAP_SURFACE_BASE}` : `top ${id}`;
}

export const COLOURS = {
  takeoff: '#d62728',
  otherFace: '#1f77b4',
  flight: '#e4572e',
  control: '#222222',
  guide: '#ffb000',
  roadmapGuide: '#7b5800',
  region: '#00897b',
  rod: '#5a3b1c',
  cable: '#f0a030',
  obstacle: '#9aa0a6',
  mapCell: '#8d8f94',
  bounds: '#888888',
  measured: '#c2185b',
  planned: '#1b5e20',
  simRod: '#8e24aa',
};

/// Distance (m) to colour for the ESDF slice: inside obstacles dark red, then warm to cool.
export function esdfColour(d, dMax) {
  if (d < 0) return [120, 20, 30];
  const u = Math.min(d / dMax, 1);
  const stops = [
    [0.0, [215, 48, 39]],
    [0.25, [252, 141, 89]],
    [0.5, [254, 224, 144]],
    [0.75, [145, 191, 219]],
    [1.0, [69, 117, 180]],
  ];
  for (let i = 1; i < stops.length; ++i) {
    if (u <= stops[i][0]) {
      const [u0, c0] = stops[i - 1];
      const [u1, c1] = stops[i];
      const f = (u - u0) / (u1 - u0);
      return c0.map((c, k) => Math.round(c + (c1[k] - c) * f));
    }
  }
  return stops[stops.length - 1][1];
}
