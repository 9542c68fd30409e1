// The project stored inside an exported animation GLB, so the file is also the project file:
// the cage (positions and triangles), the coordinates kind, the animation settings and every
// key with its time, and how the file's vertices map back to the source mesh's (UV seams split
// vertices on export). It lives in the glTF root's `extras.cagedeform`, which viewers ignore.
//
// JSON (numbers are written by JSON.stringify, which round-trips float64 exactly):
//   { "format": 1,
//     "coordinates": "mvc",
//     "mesh": { "vertexCount": N, "seamSource": [source vertex of file vertex N, N+1, …] },
//     "cage": { "positions": [x, y, z, …], "triangles": [a, b, c, …] },
//     "animation": { "duration", "fps", "loop", "interpolation",
//                    "keys": [ { "time", "pose": [x, y, z, …], "stretch": [sx, sy, sz] }, … ] } }
// `format` is the version: a newer one is refused with a message, older ones keep reading.
import {
  checkAnimationSettings, checkKeys, AnimationError, type AnimationSettings, type KeyData,
} from '../animation/key_track';
import type { Stretch } from '../animation/cage_stretch';

/** The project format this code writes and reads. */
export const PROJECT_FORMAT = 1;

/** The key under the glTF root's extras. */
export const PROJECT_EXTRAS_KEY = 'cagedeform';

export interface ProjectData {
  /** The deformation's coordinates kind ('mvc' today; kept as written so newer kinds can travel). */
  coordinates: string;
  cage: { positions: Float64Array; triangles: Int32Array };
  settings: AnimationSettings;
  keys: KeyData[];
}

/** How the file's vertices map to the source mesh: file vertex N + i is source seamSource[i]. */
export interface SourceVertexMap {
  vertexCount: number;
  seamSource: Int32Array;
}

/** A project that cannot be read, with the reason. */
export class ProjectFormatError extends Error {
  constructor(readonly reason: string) {
    super(reason);
    this.name = 'ProjectFormatError';
  }
}

const fail = (reason: string): never => { throw new ProjectFormatError(reason); };

/** The JSON object to store under extras.cagedeform. */
export function projectToJson(project: ProjectData, vertices: SourceVertexMap): Record<string, unknown> {
  return {
    format: PROJECT_FORMAT,
    coordinates: project.coordinates,
    mesh: { vertexCount: vertices.vertexCount, seamSource: Array.from(vertices.seamSource) },
    cage: { positions: Array.from(project.cage.positions), triangles: Array.from(project.cage.triangles) },
    animation: {
      ...project.settings,
      keys: project.keys.map((k) => ({ time: k.time, pose: Array.from(k.pose), stretch: [...k.stretch] })),
    },
  };
}

const isObject = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);

function numbers(x: unknown, what: string, integer: boolean): number[] {
  if (!Array.isArray(x) || !x.every((v) => typeof v === 'number' && Number.isFinite(v) && (!integer || Number.isInteger(v))))
    fail(`${what} must be a list of ${integer ? 'whole ' : ''}numbers`);
  return x as number[];
}

/**
 * Reads extras.cagedeform.
 * @param fileVertexCount  vertices of the file's mesh, to check the seam map against
 * @throws ProjectFormatError saying what is wrong (newer format, a bad field, bad keys)
 */
export function projectFromJson(json: unknown, fileVertexCount: number): { project: ProjectData; vertices: SourceVertexMap } {
  if (!isObject(json)) return fail('the cagedeform project data is not an object');
  const format = json.format;
  if (!(typeof format === 'number' && Number.isInteger(format) && format >= 1)) return fail('the project format number is missing');
  if (format > PROJECT_FORMAT) fail(`the project was saved by a newer version of the app (project format ${format}; this app reads format ${PROJECT_FORMAT}); update the app`);
  const coordinates = json.coordinates;
  if (typeof coordinates !== 'string' || !/^[a-z][a-z0-9_-]{0,31}$/.test(coordinates)) fail('the coordinates kind is missing or not a name');

  if (!isObject(json.mesh)) return fail('the project has no mesh section');
  const vertexCount = json.mesh.vertexCount;
  const seam = numbers(json.mesh.seamSource, 'mesh.seamSource', true);
  if (!(typeof vertexCount === 'number' && Number.isInteger(vertexCount) && vertexCount >= 1 && vertexCount + seam.length === fileVertexCount))
    fail(`the project's vertex map (${String(vertexCount)} vertices + ${seam.length} seam copies) does not match the file's ${fileVertexCount} vertices`);
  if (!seam.every((v) => v >= 0 && v < (vertexCount as number))) fail('a seam copy names a vertex that does not exist');

  if (!isObject(json.cage)) return fail('the project has no cage');
  const positions = numbers(json.cage.positions, 'cage.positions', false);
  const triangles = numbers(json.cage.triangles, 'cage.triangles', true);
  const cageVertices = positions.length / 3;
  if (positions.length === 0 || positions.length % 3 !== 0) fail('the cage positions are not whole vertices (3 numbers each)');
  if (triangles.length < 12 || triangles.length % 3 !== 0) fail('the cage triangles are not whole triangles, or fewer than 4');
  if (!triangles.every((v) => v >= 0 && v < cageVertices)) fail(`a cage triangle names a vertex outside 1..${cageVertices}`);

  if (!isObject(json.animation)) return fail('the project has no animation section');
  let settings: AnimationSettings;
  const keys: KeyData[] = [];
  try {
    settings = checkAnimationSettings(json.animation);
    const list = json.animation.keys;
    if (!Array.isArray(list)) return fail('the animation keys are missing');
    list.forEach((k, i) => {
      if (!isObject(k)) return fail(`key ${i + 1} is not an object`);
      keys.push({
        time: k.time as number,
        pose: Float64Array.from(numbers(k.pose, `key ${i + 1} pose`, false)),
        stretch: numbers(k.stretch, `key ${i + 1} stretch`, false) as Stretch,
      });
    });
    checkKeys(keys, cageVertices, settings.duration);
  } catch (e) {
    if (e instanceof AnimationError) fail(e.reason);
    throw e;
  }
  return {
    project: { coordinates: coordinates as string, cage: { positions: Float64Array.from(positions), triangles: Int32Array.from(triangles) }, settings: settings!, keys },
    vertices: { vertexCount: vertexCount as number, seamSource: Int32Array.from(seam) },
  };
}
