#!/usr/bin/env python3
"""The longest function bodies in the product code (not tests/), by brace matching: a heuristic
for the code-health bar (no product function over 150 lines). usage: scripts/function-lengths.py [N]
prints N (default 15) lines of LENGTH FILE START_LINE, longest first."""
import re,subprocess,sys
files=subprocess.check_output(['git','ls-files','*.cpp','*.hpp'],text=True).split()
files=[f for f in files if not f.startswith('tests/')]
res=[]
for f in files:
    src=open(f).read()
    # strip comments and strings crudely
    s=re.sub(r'//[^\n]*','',src)
    s=re.sub(r'/\*.*?\*/',lambda m:'\n'*m.group(0).count('\n'),s,flags=re.S)
    s=re.sub(r'R"(\w*)\((.*?)\)\1"',lambda m:'""'+'\n'*m.group(0).count('\n'),s,flags=re.S)
    s=re.sub(r'"(\\.|[^"\\\n])*"','""',s)
    s=re.sub(r"'(\\.|[^'\\\n])*'","''",s)
    depth=0;stack=[];line=1
    i=0
    while i<len(s):
        c=s[i]
        if c=='\n': line+=1
        elif c=='{':
            # look back for ')' possibly followed by qualifiers => function body
            j=i-1
            pre=s[max(0,i-200):i]
            m=re.search(r'\)\s*(const|noexcept|override|final|mutable|->\s*[\w:<>,\s\*&]+|\s)*$',pre)
            isfn = m is not None and not re.search(r'\b(if|for|while|switch|catch)\s*\([^()]*(\([^()]*\))*[^()]*\)\s*$',pre)
            stack.append((isfn,line))
        elif c=='}':
            if stack:
                isfn,l0=stack.pop()
                if isfn and not any(x[0] for x in stack):
                    res.append((line-l0+1,f,l0))
        i+=1
res.sort(reverse=True)
for n,f,l in res[:int(sys.argv[1]) if len(sys.argv)>1 else 15]: print(n,f,l)
