// Argument parsing shared by the subcommands (node:util parseArgs, strict).
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { CliError } from './node_core';

function strict(args: string[], options: ParseArgsConfig['options']) {
  try {
    const parsed = parseArgs({ args, options, allowPositionals: true, strict: true });
    return { values: parsed.values as Record<string, string | boolean | undefined>, positionals: parsed.positionals };
  } catch (error) {
    throw new CliError(error instanceof Error ? error.message : String(error));
  }
}

export function parse(args: string[], options: ParseArgsConfig['options'], positionals: string[]) {
  const parsed = strict(args, options);
  if (parsed.positionals.length !== positionals.length)
    throw new CliError(`expected ${positionals.join(' ')} (got ${parsed.positionals.length} file arguments)`);
  return { values: parsed.values, files: parsed.positionals };
}

/** Like parse(), for commands taking the `fixed` files then one or more further files. */
export function parseWithList(args: string[], options: ParseArgsConfig['options'], fixed: string[], list: string) {
  const parsed = strict(args, options);
  if (parsed.positionals.length < fixed.length + 1)
    throw new CliError(`expected ${fixed.join(' ')} ${list} (got ${parsed.positionals.length} file arguments)`);
  return { values: parsed.values, files: parsed.positionals.slice(0, fixed.length), list: parsed.positionals.slice(fixed.length) };
}

export function numberOption(value: string | boolean | undefined, name: string, min: number, max: number): number | undefined {
  if (value === undefined) return undefined;
  const n = Number(value);
  if (typeof value !== 'string' || !Number.isFinite(n) || n < min || n > max)
    throw new CliError(`--${name} must be a number from ${min} to ${max} (got ${String(value)})`);
  return n;
}
