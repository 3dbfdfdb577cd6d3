# The course website on GitHub Pages: on every push to main (and on demand), a clean checkout
# builds the site (`course.py build --only site`: the student edition, then the site rendered
# from its stored outputs, nothing executed) and deploys build/site/. The launch links point to
# this repository's student branch on Binder and, if the repository variable JUPYTERHUB_URL is
# set (Settings > Secrets and variables > Actions > Variables), to that JupyterHub.
# Settings > Pages > Source must be "GitHub Actions".
name: Pages

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Build the course website (course.py build --only site)
        env:
          HUB: ${{ vars.JUPYTERHUB_URL }}
        run: |
          python3 course.py build --only site \
            --repo "https://github.com/${{ github.repository }}" ${HUB:+--hub "$HUB"}
      - uses: actions/upload-pages-artifact@v3
        with:
          path: build/site

  deploy:
    needs: build
    runs-on: ubuntu-latest
    timeout-minutes: 10
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
