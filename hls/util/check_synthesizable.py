#!/usr/bin/env python3
"""Fails on C++ constructs that Vitis HLS cannot synthesize, in the kernel sources under hls/.

usage: check_synthesizable.py [--self-test] [ROOT_OR_FILE ...]   (default root: the hls/ folder holding this script)

Checked in every .h/.hpp/.cc/.cpp under the given roots, except host-only files: hls/common/hls_compat.h (the
C-sim shim, replaced by the vendor headers under synthesis), *_csim.* and *_tb.* (host wrappers and testbenches),
and hls/util/ (this tool and its fixtures). Comments and string literals are ignored.

Rules: dynamic memory (new, delete, malloc/calloc/realloc/free), exceptions (throw/try/catch), standard
containers and other heap users (std::vector/map/set/string/deque/list/unordered_*, std::function, smart
pointers, and their #includes), unbounded loops (for(;;), while(true)/while(1), and any while/do loop without a
'#pragma HLS LOOP_TRIPCOUNT' in its body), goto, and direct recursion (a function whose body calls its own
name). Mutual recursion across functions is not detected.

Exit status: 0 clean, 1 violations found (listed as file:line: rule: code), 2 usage error.
"""

import os
import re
import sys

SOURCE_EXTENSIONS = (".h", ".hpp", ".cc", ".cpp")
HOST_ONLY = re.compile(r"(_csim|_tb)\.[^/]*$")

HEAP_TYPES = r"(vector|map|multimap|set|multiset|string|deque|list|forward_list|unordered_map|unordered_set|" \
             r"function|shared_ptr|unique_ptr|make_shared|make_unique)"

# (rule name, compiled regex) applied to comment- and string-free code.
LINE_RULES = [
    ("dynamic memory (new)", re.compile(r"\bnew\b")),
    # "= delete" (a deleted function) is fine; any other delete frees memory.
    ("dynamic memory (delete)", re.compile(r"(?<!=)(?<!=\s)(?<!=\s\s)\bdelete\b")),
    ("dynamic memory (malloc/free)", re.compile(r"\b(malloc|calloc|realloc|free)\s*\(")),
    ("exceptions", re.compile(r"\b(throw|try|catch)\b")),
    ("heap-using std type", re.compile(r"\bstd\s*::\s*" + HEAP_TYPES + r"\b")),
    ("heap-using std header", re.compile(r"#\s*include\s*<" + HEAP_TYPES + r">")),
    ("unbounded loop for(;;)", re.compile(r"\bfor\s*\(\s*;\s*;\s*\)")),
    ("unbounded loop while(true)", re.compile(r"\bwhile\s*\(\s*(true|1)\s*\)")),
    ("goto", re.compile(r"\bgoto\b")),
]

KEYWORDS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "alignof", "decltype", "static_assert",
            "defined", "do", "else", "case"}


def strip_comments_and_strings(text):
    """Blanks out comments, string and char literals, keeping newlines so line numbers stay right."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if c == "/" and nxt == "/":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c == "/" and nxt == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def matching_brace(code, open_index):
    depth = 0
    for j in range(open_index, len(code)):
        if code[j] == "{":
            depth += 1
        elif code[j] == "}":
            depth -= 1
            if depth == 0:
                return j
    return len(code) - 1


def line_of(code, index):
    return code.count("\n", 0, index) + 1


def check_text(text, name):
    """Returns a list of (line, rule, snippet) for one source text."""
    code = strip_comments_and_strings(text)
    raw_lines = text.split("\n")
    found = []

    def add(index, rule):
        line = line_of(code, index)
        found.append((line, rule, raw_lines[line - 1].strip() if line - 1 < len(raw_lines) else ""))

    for offset, line in enumerate_lines(code):
        for rule, pattern in LINE_RULES:
            m = pattern.search(line)
            if m:
                add(offset + m.start(), rule)

    # while / do loops need a trip-count pragma in their body (the pragma survives comment stripping).
    for m in re.finditer(r"\b(while|do)\b", code):
        if m.group(1) == "while":
            # The 'while' that closes a do-while is checked with its 'do'.
            before = code[:m.start()].rstrip()
            if before.endswith("}") and is_do_body_end(code, len(before) - 1):
                continue
            paren = code.find("(", m.end())
            depth, j = 0, paren
            while j < len(code):
                if code[j] == "(":
                    depth += 1
                elif code[j] == ")":
                    depth -= 1
                    if depth == 0:
                        break
                j += 1
            body_start = j + 1
        else:
            body_start = m.end()
        k = body_start
        while k < len(code) and code[k].isspace():
            k += 1
        if k < len(code) and code[k] == "{":
            body = code[k:matching_brace(code, k) + 1]
        else:
            end = code.find(";", k)
            body = code[k:end + 1]
        if not re.search(r"#\s*pragma\s+HLS\s+LOOP_TRIPCOUNT", body):
            add(m.start(), m.group(1) + " loop without #pragma HLS LOOP_TRIPCOUNT")

    # Direct recursion: a function definition whose body calls its own name.
    header = re.compile(r"\b([A-Za-z_]\w*)\s*\(([^;{}()]|\([^;{}()]*\))*\)\s*(const\s*)?(noexcept\s*)?(->\s*[\w:<>, ]+)?\s*\{")
    for m in header.finditer(code):
        fn = m.group(1)
        if fn in KEYWORDS:
            continue
        open_index = code.find("{", m.end() - 1)
        body = code[open_index + 1:matching_brace(code, open_index)]
        call = re.search(r"(?<![\w.>])" + re.escape(fn) + r"\s*\(", body)
        if call:
            add(open_index + 1 + call.start(), "recursion (" + fn + " calls itself)")
    found.sort()
    return found


def is_do_body_end(code, close_index):
    """True if the '}' at close_index closes the body of a 'do' statement."""
    depth = 0
    for j in range(close_index, -1, -1):
        if code[j] == "}":
            depth += 1
        elif code[j] == "{":
            depth -= 1
            if depth == 0:
                return re.search(r"\bdo\s*$", code[:j]) is not None
    return False


def enumerate_lines(code):
    offset = 0
    for line in code.split("\n"):
        yield offset, line
        offset += len(line) + 1


def is_checked(path, root):
    rel = os.path.relpath(path, root).replace(os.sep, "/")
    if not path.endswith(SOURCE_EXTENSIONS):
        return False
    if HOST_ONLY.search(rel):
        return False
    if rel == "common/hls_compat.h" or rel.endswith("/common/hls_compat.h"):
        return False
    if rel.startswith("util/") or "/util/" in rel:
        return False
    return True


def collect(target):
    if os.path.isfile(target):
        return [target]
    files = []
    for dirpath, _, names in os.walk(target):
        for n in sorted(names):
            p = os.path.join(dirpath, n)
            if is_checked(p, target):
                files.append(p)
    return sorted(files)


SELF_TEST_BAD = {
    "new": "void f(int n) { int* p = new int[n]; p[0] = 1; }",
    "delete": "void f(int* p) { delete[] p; }",
    "malloc": "void f() { void* p = malloc(4); (void)p; }",
    "free": "void f(void* p) { free(p); }",
    "throw": "void f(int x) { if (x) throw 1; }",
    "try": "void f() { try { g(); } catch (...) {} }",
    "vector": "void f() { std::vector<int> v; }",
    "map": "void f() { std::map<int, int> m; }",
    "string": "void f() { std::string s; }",
    "deque": "void f() { std :: deque<int> d; }",
    "include": "#include <vector>\nvoid f() {}",
    "for(;;)": "void f() { for (;;) { g(); } }",
    "while(true)": "void f() { while (true) { g(); } }",
    "while(1)": "void f() { while(1) g(); }",
    "while without tripcount": "void f(int n) { int i = 0; while (i < n) { ++i; } }",
    "do without tripcount": "void f(int n) { int i = 0; do { ++i; } while (i < n); }",
    "goto": "void f() { again: goto again; }",
    "recursion": "int fact(int n) { return n <= 1 ? 1 : n * fact(n - 1); }",
    "recursive method": "struct S {\n  int depth(int n) const {\n    if (n == 0) return 0;\n    return 1 + depth(n - 1);\n  }\n};",
}

SELF_TEST_GOOD = {
    "bounded loops": "void f(int n) {\n  for (int i = 0; i < n; ++i) {\n#pragma HLS LOOP_TRIPCOUNT max = 16\n    g(i);\n  }\n}",
    "while with tripcount": "void f(int n) {\n  int i = 0;\n  while (i < n) {\n#pragma HLS LOOP_TRIPCOUNT max = 8\n    ++i;\n  }\n}",
    "do with tripcount": "void f(int n) {\n  int i = 0;\n  do {\n#pragma HLS LOOP_TRIPCOUNT max = 8\n    ++i;\n  } while (i < n);\n}",
    "words in comments and strings": "// new vector, throw, goto, while (true)\nconst char* s = \"std::vector new delete\";\nvoid f() {}",
    "deleted copy": "struct S { S(const S&) = delete; S& operator=(const S&) = delete; };",
    "identifiers containing keywords": "int renew(int newer) { return newer; }\nint g(int x) { return renew(x); }",
    "calls to other functions": "int a(int x) { return x + 1; }\nint b(int x) { return a(x) * 2; }",
}


def self_test():
    failures = []
    for label, snippet in SELF_TEST_BAD.items():
        if not check_text(snippet, label):
            failures.append("not flagged: " + label)
    for label, snippet in SELF_TEST_GOOD.items():
        hits = check_text(snippet, label)
        if hits:
            failures.append("false positive on '%s': %s" % (label, hits))
    for f in failures:
        print("self-test: " + f)
    print("self-test: %d bad snippets, %d good snippets, %d failures" %
          (len(SELF_TEST_BAD), len(SELF_TEST_GOOD), len(failures)))
    return 1 if failures else 0


def main(argv):
    args = argv[1:]
    if "-h" in args or "--help" in args:
        print(__doc__)
        return 0
    if "--self-test" in args:
        return self_test()
    targets = args or [os.path.dirname(os.path.dirname(os.path.abspath(__file__)))]
    files = []
    for t in targets:
        if not os.path.exists(t):
            print("check_synthesizable: no such file or folder: " + t, file=sys.stderr)
            return 2
        files += collect(t)
    violations = 0
    for path in files:
        with open(path, encoding="utf-8", errors="replace") as fh:
            for line, rule, snippet in check_text(fh.read(), path):
                print("%s:%d: %s: %s" % (path, line, rule, snippet))
                violations += 1
    print("check_synthesizable: %d file(s), %d violation(s)" % (len(files), violations))
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
