"""ntrailer.InputError: invalid input (a config, a --set override, a plugin), with where it is."""

import re

# The C++ messages: "FILE:LINE:COL: KEY.PATH: message", "--set KEY: KEY.PATH: message",
# "FILE: KEY.PATH: message" (no position known) and "--set KEY=VALUE: message".
_LOCATED = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<column>\d+): (?:(?P<key>[^\s:]*): )?(?P<message>.*)$", re.S)
_SET = re.compile(r"^--set (?P<set>[^\s:=]+)(?:=[^:]*)?: (?:(?P<key>[^\s:]+): )?(?P<message>.*)$", re.S)
_FILE_KEY = re.compile(r"^(?P<file>[^\s:]+): (?P<key>[A-Za-z_][\w.]*): (?P<message>.*)$", re.S)
_FILE = re.compile(r"^(?P<file>[^\s:]+\.ya?ml|<dict>): (?P<message>.*)$", re.S)


class InputError(ValueError):
    """Invalid input, as the CLI reports it with exit status 2.

    Attributes (None when the message does not say):
      key_path  the config key at fault, e.g. "controller.gains.0"
      file      the config file (or "<dict>" for a config given as a dict)
      line, column  1-based position in the file
      set       the --set override at fault ("KEY.PATH"), if an override caused it
      message   the reason, without the location
    """

    def __init__(self, text):
        super().__init__(text)
        self.text = text
        self.key_path = self.file = self.line = self.column = self.set = None
        self.message = text
        m = _LOCATED.match(text)
        if m:
            self.file, self.key_path, self.message = m["file"], m["key"] or None, m["message"]
            self.line, self.column = int(m["line"]), int(m["column"])
            return
        m = _SET.match(text)
        if m:
            self.set = m["set"]
            self.key_path = m["key"] or m["set"]
            self.message = m["message"]
            return
        m = _FILE_KEY.match(text)
        if m:
            self.file, self.key_path, self.message = m["file"], m["key"], m["message"]
            return
        m = _FILE.match(text)
        if m:
            self.file, self.message = m["file"], m["message"]
