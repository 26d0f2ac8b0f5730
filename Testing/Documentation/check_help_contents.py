"""Help.Contents: the Qt help file the plugin embeds (SonicVolume.qch, an SQLite database) holds
the user's guide and the proxies' pages, and nothing in them points nowhere.

Checks, reading the .qch with Python's sqlite3 (the file format of QtHelp, Qt 5 and 6):
- the namespace is SonicVolume.org, with the virtual folder SonicVolume;
- every page of the table of contents (Plugin/Documentation/toc.xml) is in the file, among
  them every guide page (Plugin/Documentation/*.md) and a page per filter, source and writer
  proxy of the plugin's XML (filters.RaySonification.html, ...);
- every relative link and picture of every guide page resolves to a file in the help file,
  and every link of the source pages into the source tree (../../Data/x.wav) to a file there;
- no guide page names a work item of the project ("issue 16", "(issue 14)").
Usage: python3 check_help_contents.py QCH DOCUMENTATION_DIR XML_DIR...
"""
import glob
import os
import re
import sqlite3
import sys
import xml.etree.ElementTree as ET
import zlib


def qt_uncompress(blob):
    """qCompress's format: a 4-byte big-endian length, then a zlib stream."""
    return zlib.decompress(bytes(blob)[4:]) if blob else b""


def main():
    qch, doc_dir, xml_dirs = sys.argv[1], sys.argv[2], sys.argv[3:]
    failures = []
    db = sqlite3.connect("file:%s?mode=ro" % qch, uri=True)
    namespaces = [r[0] for r in db.execute("SELECT Name FROM NamespaceTable")]
    folders = [r[0] for r in db.execute("SELECT Name FROM FolderTable")]
    if namespaces != ["SonicVolume.org"] or folders != ["SonicVolume"]:
        failures.append("namespace %s, folder %s (want SonicVolume.org, SonicVolume)"
                        % (namespaces, folders))
    files = {}
    for name, data in db.execute("SELECT FileNameTable.Name, FileDataTable.Data FROM FileNameTable "
                                 "JOIN FileDataTable ON FileNameTable.FileId = FileDataTable.Id"):
        files[name] = qt_uncompress(data)

    toc = ET.parse(os.path.join(doc_dir, "toc.xml"))
    refs = {s.get("ref") for s in toc.iter("section")}
    for ref in sorted(refs):
        if ref not in files:
            failures.append("the table of contents names %s, which is not in the help" % ref)
    pages = sorted(os.path.basename(p) for p in glob.glob(os.path.join(doc_dir, "*.md")))
    for page in pages:
        if page not in refs:
            failures.append("guide page %s is not in the table of contents" % page)
    proxies = []
    for xml_dir in xml_dirs:
        for path in glob.glob(os.path.join(xml_dir, "*.xml")):
            for group in ET.parse(path).getroot().iter("ProxyGroup"):
                for proxy in group:
                    if group.get("name") in ("filters", "sources", "writers") and proxy.get("label"):
                        proxies.append("%s.%s.html" % (group.get("name"), proxy.get("name")))
    for page in sorted(set(proxies)):
        if page not in files:
            failures.append("no help page %s for the proxy" % page)
        elif page not in refs:
            failures.append("the proxy's page %s is not in the table of contents" % page)

    if "index.html" not in files:
        failures.append("no index.html: ParaView 5.13 opens it when SonicVolume's pages come first")
    else:
        for target in re.findall(r'href="([^"#:]+)"', files["index.html"].decode("utf-8")):
            if target not in files:
                failures.append("index.html links %s, which is not in the help" % target)
    link = re.compile(r"\]\(([^)\s]+)\)")
    for page in pages:
        text = files.get(page, b"").decode("utf-8")
        if not text:
            failures.append("guide page %s is empty or missing in the help" % page)
        for target in link.findall(text):
            target = target.split("#")[0]
            if not target or re.match(r"[a-z]+:", target):
                continue  # an anchor on the page, or http(s)/mailto
            if target not in files:
                failures.append("%s links %s, which is not in the help" % (page, target))
        with open(os.path.join(doc_dir, page), encoding="utf-8") as f:
            for target in link.findall(f.read()):
                target = target.split("#")[0]
                if target.startswith("../") or target.startswith("videos/"):
                    if not os.path.exists(os.path.join(doc_dir, target)):
                        failures.append("%s links %s, which is not in the source tree"
                                        % (page, target))
        for match in re.finditer(r"\(?\bissues? \d+\)?", text):
            failures.append("%s names a work item: %r" % (page, match.group(0)))
    if failures:
        for f in failures:
            print("FAIL:", f)
        sys.exit(1)
    print("help: %d files, %d guide pages, %d proxy pages, every link resolves"
          % (len(files), len(pages), len(set(proxies))))


if __name__ == "__main__":
    main()
