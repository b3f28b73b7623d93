# agent: see README
