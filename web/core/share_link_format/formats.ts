// The link format versions: which this app writes and reads, the limits every version shares,
// and what differs between versions (the optional sections a version may carry, the cage
// generator a generated cage implies). Everything that depends on the version is here.
import { fail } from './errors';

/**
 * The newest link format this code writes and reads (formats 1 and 2 open too). Format 3 adds
 * the edited-cage section; a link without an edited cage is still written in format 1 or 2.
 */
export const SHARE_LINK_VERSION = 3;
/** Longest fragment accepted (characters), far above any real pose (typically < 2,000). */
export const MAX_SHARE_LINK_CHARS = 1 << 20;
/** Largest decompressed payload accepted (4 MiB): stops decompression bombs. */
export const MAX_SHARE_PAYLOAD_BYTES = 4 << 20;
/** Largest cage a link can move. */
export const MAX_SHARE_CAGE_VERTICES = 200_000;
/** Quantisation: the step is the rest cage's bounding-box diagonal divided by this. */
export const SHARE_STEPS_PER_DIAGONAL = 2 ** 20;
/** The oldest format this app reads. */
export const OLDEST_SHARE_LINK_VERSION = 1;
export type ShareLinkVersion = 1 | 2 | 3;

/**
 * Refuses a format this app cannot read, saying why (newer: update the app).
 * @returns the version, as one this app reads
 */
export function readableVersion(version: number): ShareLinkVersion {
  if (version > SHARE_LINK_VERSION) {
    fail(`the link was made by a newer version of the app (link format ${version}; this app reads format ${SHARE_LINK_VERSION}); update the app`);
  }
  if (version < OLDEST_SHARE_LINK_VERSION) fail(`this is not a pose link (unknown format ${version})`);
  return version as ShareLinkVersion;
}

/** Marks the optional stretch section after the displacement. */
export const STRETCH_TAG = 0x53;
/** Marks the optional animation section (format 2). */
export const ANIMATION_TAG = 0x41;
/**
 * Marks the optional coordinates section (format 2, last): one byte, the index in
 * COORDINATE_KINDS. Written only for Green, so MVC links are as before and older links (which
 * never have it) open with mean value coordinates.
 */
export const COORDINATES_TAG = 0x47;
/** Marks the optional edited-cage section (format 3, cage_edit_section.ts). */
export const CAGE_EDIT_TAG = 0x45;
/** The optional sections, in the order they are written; each appears at most once. */
export const SECTION_ORDER = [STRETCH_TAG, ANIMATION_TAG, COORDINATES_TAG, CAGE_EDIT_TAG];

/** Whether a link of `version` may carry the section `tag`: format 1 has the stretch only, format 2 no edited cage. */
export function sectionAllowed(version: ShareLinkVersion, tag: number): boolean {
  if (tag === CAGE_EDIT_TAG) return version >= 3;
  return version >= 2 || tag === STRETCH_TAG;
}

/**
 * The generator version of a generated cage whose link does not say (flag 4 absent): format 1
 * links were all made by generator 1, format 2 links before the flag by generator 2; format 3
 * links write the flag for any generator but 4.
 */
export const IMPLIED_CAGE_GENERATOR: Record<ShareLinkVersion, number> = { 1: 1, 2: 2, 3: 4 };
