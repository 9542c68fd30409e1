// Import rules of the house (npm test runs `depcruise web`): web/core wraps the wasm and is
// shared by the page, the workers and the CLI, so it imports neither the page, the CLI nor
// three.js / lil-gui; the page and the CLI never import each other; nothing imports in a cycle.
// Type-only imports count (tsPreCompilationDeps), since a cycle of types is still a knot.
/** @type {import('dependency-cruiser').IConfiguration} */
module.exports = {
  forbidden: [
    {
      name: 'no-cycles',
      severity: 'error',
      comment: 'A module must not reach itself through its imports.',
      from: {},
      to: { circular: true },
    },
    {
      name: 'core-not-on-app-or-cli',
      severity: 'error',
      comment: 'web/core is shared by the page, the workers and the CLI; it sits below both.',
      from: { path: '^web/core/' },
      to: { path: '^web/(app|cli)/' },
    },
    {
      name: 'core-without-three-or-dom-libraries',
      severity: 'error',
      comment: 'web/core runs in Node and in workers: no three.js, no page libraries.',
      from: { path: '^web/core/' },
      to: { path: 'node_modules/(three|three-mesh-bvh|lil-gui)/' },
    },
    {
      name: 'app-not-on-cli',
      severity: 'error',
      comment: 'The page and the CLI both sit on web/core, never on each other.',
      from: { path: '^web/app/' },
      to: { path: '^web/cli/' },
    },
    {
      name: 'cli-not-on-app',
      severity: 'error',
      comment: 'The page and the CLI both sit on web/core, never on each other.',
      from: { path: '^web/cli/' },
      to: { path: '^web/app/' },
    },
    {
      name: 'not-to-unresolvable',
      severity: 'error',
      comment: 'An import that resolves to nothing is a typo or a missing package.',
      from: {},
      to: { couldNotResolve: true },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    exclude: { path: 'web/core/generated/' },
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.json' },
    enhancedResolveOptions: { exportsFields: ['exports'], conditionNames: ['import', 'require', 'node', 'default', 'types'] },
  },
};
