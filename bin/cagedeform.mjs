#!/usr/bin/env node
// Launcher for the command-line tool: the CLI is TypeScript (web/cli/main.ts) on the same
// core modules as the page, run through tsx's loader.
import { register } from 'tsx/esm/api';

register();
const { main } = await import('../web/cli/main.ts');
process.exitCode = await main(process.argv.slice(2));
