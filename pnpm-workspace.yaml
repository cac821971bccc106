packages:
  - packages/*
  - apps/*
  - test

# One version of each shared dependency for the whole workspace.
catalog:
  three: 0.187.0
  '@types/three': 0.187.0
  fast-xml-parser: ^5.12.1
  puppeteer: ^24.43.1
  vite: ^7.3.8
  esbuild: ^0.27.0

# pnpm 10 runs no install scripts unless listed here. puppeteer's own script
# downloads Chrome, which this project never needs (see README, "Browser").
onlyBuiltDependencies:
  - esbuild
ignoredBuiltDependencies:
  - puppeteer
