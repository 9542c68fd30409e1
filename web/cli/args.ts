// Argument parsing shared by the subcommands (node:util parseArgs, strict).
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { CliError } from './node_core';

export function parse(args: string[], options: ParseArgsConfig['options'], positionals: string[]) {
  let parsed;
  try {
    parsed = parseArgs({ args, options, allowPositionals: true, strict: true });
  } catch (error) {
    throw new CliError(error instanceof Error ? error.message : String(error));
  }
  if (parsed.positionals.length !== positionals.length)
    throw new CliError(`expected ${positionals.join(' ')} (got ${parsed.positionals.length} file arguments)`);
  return { values: parsed.values as Record<string, string | boolean | undefined>, files: parsed.positionals };
}

export function numberOption(value: string | boolean | undefined, name: string, min: number, max: number): number | undefined {
  if (value === undefined) return undefined;
  const n = Number(value);
  if (typeof value !== 'string' || !Number.isFinite(n) || n < min || n > max)
    throw new CliError(`--${name} must be a number from ${min} to ${max} (got ${String(value)})`);
  return n;
}
