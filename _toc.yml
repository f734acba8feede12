# Table of contents (Jupyter Book 1). Chapters are added below `root` as they are written.
format: jb-book
root: book/intro
