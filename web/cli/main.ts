// `cagedeform`: the command-line tool on the same wasm core as the page. Each subcommand
// prints a JSON summary as its last stdout line; bad input gives a one-line message on
// stderr and exit status 1.
import { CliError } from './node_core';
import { infoCommand, infoHelp } from './info_command';
import { bindCommand, bindHelp } from './bind_command';
import { deformCommand, deformHelp } from './deform_command';
import { cageCommand, cageHelp } from './cage_command';
import { animateCommand, animateHelp } from './animate_command';
import { sampleCommand, sampleHelp } from './sample_command';

interface Command {
  help: string;
  run(args: string[]): Promise<object>;
}

const commands: Record<string, Command> = {
  info: { help: infoHelp, run: infoCommand },
  bind: { help: bindHelp, run: bindCommand },
  deform: { help: deformHelp, run: deformCommand },
  cage: { help: cageHelp, run: cageCommand },
  animate: { help: animateHelp, run: animateCommand },
  sample: { help: sampleHelp, run: sampleCommand },
};

export function usage(): string {
  return [
    'usage: cagedeform <command> [options]',
    '',
    'commands:',
    ...Object.values(commands).map((c) => '  ' + c.help),
    '',
    'Each command prints a JSON summary as its last line of output.',
  ].join('\n');
}

export async function main(argv: string[]): Promise<number> {
  const [name, ...rest] = argv;
  if (!name || name === '--help' || name === '-h' || name === 'help') {
    console.log(usage());
    return name ? 0 : 1;
  }
  const command = commands[name];
  if (!command) {
    console.error(`cagedeform: unknown command "${name}" (try --help)`);
    return 1;
  }
  if (rest.includes('--help') || rest.includes('-h')) {
    console.log('usage: cagedeform ' + command.help);
    return 0;
  }
  try {
    const summary = await command.run(rest);
    console.log(JSON.stringify(summary));
    return 0;
  } catch (error) {
    const message = error instanceof CliError || error instanceof Error ? error.message : String(error);
    console.error('cagedeform ' + name + ': ' + message.split('\n')[0]);
    return 1;
  }
}
