// Argument parsing shared by the subcommands (node:util parseArgs, strict).
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { CliError } from './node_core';

/**
 * parseArgs takes "-3" after "--time" for an option and refuses it as ambiguous; a negative
 * number right after a string option is that option's value, as a user means it.
 */
function joinNegativeValues(args: string[], options: ParseArgsConfig['options']): string[] {
  const joined: string[] = [];
  for (let i = 0; i < args.length; i++) {
    const name = args[i].startsWith('--') ? args[i].slice(2) : '';
    const next = args[i + 1];
    if (name && options?.[name]?.type === 'string' && next !== undefined && /^-(\d|\.\d)/.test(next)) {
      joined.push(args[i] + '=' + next);
      i++;
    } else joined.push(args[i]);
  }
  return joined;
}

function strict(args: string[], options: ParseArgsConfig['options']) {
  try {
    const parsed = parseArgs({ args: joinNegativeValues(args, options), options, allowPositionals: true, strict: true });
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
