// The client-info endpoint Learning Locker's statements service asks (AUTH_REPO=fetch) whether a
// key and secret are good: 200 with the client for the one pair it is started with, 404 (no
// such client: the LRS answers 401 "Unauthorised") for any other. Usage: node auth-stub.js PORT
// KEY SECRET
const http = require('http');
const [port, key, secret] = process.argv.slice(2);
const expected = 'Basic ' + Buffer.from(key + ':' + secret).toString('base64');
http.createServer((req, res) => {
  if (req.headers.authorization !== expected) {
    res.writeHead(404, {'Content-Type': 'application/json'});
    res.end('{}');
    return;
  }
  res.writeHead(200, {'Content-Type': 'application/json'});
  res.end(JSON.stringify({
    _id: '5988f0f00000000000000001', title: 'HandsOn tests', isTrusted: true,
    lrs_id: '5988f0f00000000000000002', organisation: '5988f0f00000000000000003',
    scopes: ['all'],
    authority: {objectType: 'Agent', name: 'HandsOn tests', mbox: 'mailto:tests@handson.invalid'},
  }));
}).listen(Number(port), '127.0.0.1', () => console.log(`auth stub on ${port}`));
